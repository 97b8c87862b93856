// The light state read last.
fluent light[{"red", "green"}];
//     ^ definition.constant

// Switches the light.
action switch($c)
//     ^ definition.function
effect: light = {<$c>};
end action

proc main()
//   ^ definition.function
  switch("red");
//^ reference.call
end proc

exogenous-event changed($c)
//              ^ definition.interface
  light = {<$c>};
end exogenous-event
