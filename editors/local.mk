# editors: highlighting of .dps scripts.  Vim: ftdetect and syntax under
# $(vimfilesdir), on Vim's default runtimepath when the prefix is /usr
# (Debian); GNU nano: $(nanodir), whose *.nanorc Debian's /etc/nanorc
# includes.  Either directory can be set on the command line, e.g.
# make install vimfilesdir=$$HOME/.vim.  tests/install/names.sh checks
# their word lists against the program's.
vimfilesdir = $(datadir)/vim/vimfiles
vimftdetectdir = $(vimfilesdir)/ftdetect
dist_vimftdetect_DATA = editors/vim/ftdetect/dps.vim
vimsyntaxdir = $(vimfilesdir)/syntax
dist_vimsyntax_DATA = editors/vim/syntax/dps.vim
nanodir = $(datadir)/nano
dist_nano_DATA = editors/nano/dps.nanorc
