// `_` over a String column has no finite expansion: an error (spec 7), found statically
// (E061), so nothing runs (exit 2).
fluent at[String][{"A", "B"}];
at = {<"r1", "A">};
at -= {<_, "A">};
