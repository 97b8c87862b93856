// A zero-arity precondition that is false fails the action (exit 1); the state stays as
// after the last completed action.
fluent lamp;
fluent log[String];
action switch_off()
precondition: <> in lamp;
effect: lamp = {};
end action
log = {"start"};
switch_off();
log += {"unreachable"};
