// Zero-arity relations (spec 3): booleans, {<>} true and {} false, in facts, preconditions,
// membership, quantifiers, set algebra and the bare-tuple shorthand `<>`.
fluent lamp;
fluent door;
fact powered;
fluent log[String];

action switch_on()
precondition: powered == {<>} and not (<> in lamp);
effect: lamp += <>;
signal: "on";
end action

action switch_off()
precondition: <> in lamp;
effect: lamp -= {<>};
signal: "off";
end action

powered = {<>};
switch_on();
if lamp == {<>} then log += {"on"}; end if
switch_off();
if lamp == {} then log += {"off"}; end if
door = {<>, <>};
door = door;
if exists <> in door then log += {"door-exists"}; end if
door = door - {<>};
if not (exists <> in door) then log += {"door-gone"}; end if
if all <> in door such false then log += {"all-vacuous"}; end if
if door < powered then log += {"proper-subset"}; end if
lamp = lamp + powered;
