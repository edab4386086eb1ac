# tests/unit/plot.mk
