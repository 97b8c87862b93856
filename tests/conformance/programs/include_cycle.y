// An include cycle is an error (spec 2), found before anything runs (exit 2).
fluent ran[String];
ran = {"yes"};
@include "cycle_lib/x.y";
