// Blocks world with four blocks, solved by breadth-first planning (a Sussman anomaly with
// an extra block). Goal: the tower A on B on C, and D on the table. The loop inside
// `search` moves blocks until A stands on B; the final `test` demands the rest of the goal,
// so the planner rejects the greedy plans that put A on B too early and finds the shortest
// plan for the whole goal: C to the table, D to the table, B onto C, A onto B.
// It needs no robot: from the repository root, run
// `yagi run samples/blocks/blocks.y`
// (the console backend prints the plan's signals on stderr).

// on[b][p]: block b lies directly on p, another block or the table.
fluent on[{"A", "B", "C", "D"}][{"A", "B", "C", "D", "table"}];

// Places with nothing on them. The table always has room, so it stays clear.
fluent clear[{"A", "B", "C", "D", "table"}];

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
signal: "move " + $b + " from " + $from + " to " + $to;
end action

// Start:  C  D
//         A  B
on = {<"C", "A">, <"A", "table">, <"D", "B">, <"B", "table">};
clear = {<"C">, <"D">, <"table">};

search
  while not (<"A", "B"> in on) do
    pick <$b, $from> from on such
      pick <$to> from clear such
        move($b, $from, $to);
      end pick
    end pick
  end while
  test <"B", "C"> in on and <"D", "table"> in on;
end search

// Print the final state.
on;
