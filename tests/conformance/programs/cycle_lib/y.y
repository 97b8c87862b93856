// Half of an include cycle (include_cycle.y -> x.y -> y.y -> x.y).
@include "x.y";
fluent from_y[String];
