// Includes (spec 2): paths relative to the including file, nested includes, items spliced
// in at the include's position (the chain records the order b, c, a, main), and each file
// included at most once however it is spelled (a second b.y would be a redeclaration, a
// second c.y a second note("c")).
@include "inc_lib/a.y";
@include "inc_lib/sub/c.y";
@include "./inc_lib/b.y";
@include "inc_lib/sub/../b.y";
note("main");
