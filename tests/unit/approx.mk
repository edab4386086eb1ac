# tests/unit/approx.mk
