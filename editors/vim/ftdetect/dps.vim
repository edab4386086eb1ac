" dps scripts (dps(1)): *.dps files use the dps syntax.
au BufNewFile,BufRead *.dps setfiletype dps
