# tests/lang: .dps scripts with expected output and errors
