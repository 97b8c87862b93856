// Procedures may call each other recursively and refer to procedures declared later
// (spec 2); a stray `;` is an empty statement; `if (φ) then` and fully parenthesised
// formulas of the original dialect stay valid (spec 5, 6).
fluent log[String][String];
fluent todo[{"1", "2", "3", "4"}];
proc ping()
  pick <$x> from todo such
    todo -= {<$x>};
    log += {<"ping", $x>};
  end pick;
  if (exists <_> in todo) then pong(); end if;
end proc
proc pong()
  pick <$x> from todo such
    todo -= {<$x>};
    log += {<"pong", $x>};
  end pick
  ;
  if ((exists <_> in todo) and (true)) then ping(); end if
end proc
todo = {<_>};
ping();
