// The Sussman anomaly solved by search: the shortest plan has 3 moves (C to the table, B
// onto C, A onto B) and it is the only plan of that length; the greedy first move (B onto
// C) leads only to longer plans.
fluent on[{"A", "B", "C"}][{"A", "B", "C", "table"}];
fluent clear[{"A", "B", "C", "table"}];

action move($b, $from, $to)
precondition: <$b, $from> in on and <$b> in clear and <$to> in clear
  and $b != $to and $from != $to;
effect:
  on -= <$b, $from>;
  on += <$b, $to>;
  clear += <$from>;
  if $to != "table" then
    clear -= <$to>;
  end if
signal: "move " + $b + " " + $to;
end action

on = {<"C", "A">, <"A", "table">, <"B", "table">};
clear = {"B", "C", "table"};
search
  while not (<"A", "B"> in on and <"B", "C"> in on) do
    pick <$b, $from> from on such
      pick <$to> from clear such
        move($b, $from, $to);
      end pick
    end pick
  end while
end search
