# src/ui: plotting canvas, text printer, ncurses viewer
