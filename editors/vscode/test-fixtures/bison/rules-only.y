%%
fluent : 'f' 'l' 'u' 'e' 'n' 't' ;
%%
