// A command language for a robot, in C++ Bison: its rules talk about actions and procs.
%require "3.2"
%language "c++"
%define api.value.type variant
%define parse.error verbose
%code requires {
  #include <string>
}
%token <std::string> IDENT
%token ACTION PROC END

%%
program: items ;
items: %empty | items item ;
item: ACTION IDENT '(' ')' body END ACTION
    | PROC IDENT '(' ')' body END PROC
    ;
body: %empty ;
%%
