# completion: bash completion for the dps command line, installed as "dps"
# so that bash-completion loads it when dps is first completed.  Where:
# configure's --with-bash-completion-dir (see configure.ac).
dist_bashcompletion_DATA = completion/dps
