" Vim syntax file
" Language:    dps, the language of dps(1) (normal modes of a double pendulum)
" Filenames:   *.dps
" The word lists are the program's own: tests/install/names.sh compares
" them with `dps --list-names` (keyword, command, function, variable).

if exists("b:current_syntax")
  finish
endif
let s:cpo_save = &cpo
set cpo&vim

" statements, operators and constants: the lexer's keywords
syn keyword dpsStatement    print printf assert include save help quit exit
syn keyword dpsConditional  if else
syn keyword dpsRepeat       for in while break continue
syn keyword dpsDefine       def return
syn keyword dpsOperator     and or not
syn keyword dpsConstant     true false none

" analysis commands (a statement prints the table, a call returns it)
syn keyword dpsCommand      animate atlas bif branch compare emap energy explore fep
syn keyword dpsCommand      floquet fscan hb hbhistory levels linear lp lphistory
syn keyword dpsCommand      lyapunov nnm nnmcont nnmfolds plot poincare replot rotate set
syn keyword dpsCommand      show simulate unset

" built-in functions
syn keyword dpsFunction     abs acos all any append asin atan atan2 ceil columns
syn keyword dpsFunction     cos exp floor format heatmap isnan len linspace load
syn keyword dpsFunction     logspace
syn keyword dpsFunction     log max mean min rods round series sin sqrt str sum
syn keyword dpsFunction     table tan

" the variables a session starts with
syn keyword dpsVariable     args ascii atol digits e inf lambda mu nan pi rtol

" numbers: 1  0.5  .5  1e-3
syn match   dpsNumber       "\<\d\+\(\.\d*\)\=\([eE][-+]\=\d\+\)\=\>"
syn match   dpsNumber       "\.\d\+\([eE][-+]\=\d\+\)\=\>"

" strings with \n \t \" \\, and printf's conversions
syn match   dpsEscape       contained +\\[nt"\\]+
syn match   dpsFormat       contained "%[-+ #0]*\d*\(\.\d\+\)\=[diouxXeEfFgGcs%]"
syn region  dpsString       start=+"+ skip=+\\\\\|\\"+ end=+"+ oneline contains=dpsEscape,dpsFormat

" comments run from # to the end of the line
syn keyword dpsTodo         contained TODO FIXME XXX
syn match   dpsComment      "#.*$" contains=dpsTodo

hi def link dpsStatement    Statement
hi def link dpsConditional  Conditional
hi def link dpsRepeat       Repeat
hi def link dpsDefine       Define
hi def link dpsOperator     Operator
hi def link dpsConstant     Constant
hi def link dpsCommand      Function
hi def link dpsFunction     Function
hi def link dpsVariable     Identifier
hi def link dpsNumber       Number
hi def link dpsEscape       SpecialChar
hi def link dpsFormat       SpecialChar
hi def link dpsString       String
hi def link dpsTodo         Todo
hi def link dpsComment      Comment

let b:current_syntax = "dps"
let &cpo = s:cpo_save
unlet s:cpo_save
