// States already visited are not expanded twice (spec 8.5): the endless toggle loop has
// only two states, so the search space is finite, the search finds no plan and fails
// (exit 1) instead of running into a limit; nothing is executed.
fluent lamp;
action toggle()
effect:
  if lamp == {} then
    lamp = {<>};
  else
    lamp = {};
  end if
signal: "toggle";
end action
search
  while true do
    toggle();
  end while
end search
