%{
/* action proc(x) — fluent words in a C comment of a classic yacc file */
#include "y.tab.h"
%}
%start list
%union { int ival; }
%token <ival> DIGIT LETTER
%%
list : /* empty */
     | list stat '\n'
     ;
stat : expr { printf("%d\n", $1); }
     ;
expr : DIGIT ;
%%
