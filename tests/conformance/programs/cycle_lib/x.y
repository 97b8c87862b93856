// Half of an include cycle (include_cycle.y -> x.y -> y.y -> x.y).
@include "y.y";
fluent from_x[String];
