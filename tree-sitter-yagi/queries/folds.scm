; Folding ranges for YAGI. Editor convention (nvim-treesitter `@fold`; Helix and Zed read
; similar queries), not core tree-sitter. An editor folds a captured node only when it spans
; several lines, so single-line constructs (`choose a(); or b(); end choose`) are unaffected.

; declarations, and the effect section of an action
[
  (action_declaration)
  (procedure_declaration)
  (exogenous_event_declaration)
  (sense_declaration)
  (effect_section)
] @fold

; relations whose domains are written over several lines
[
  (fluent_declaration)
  (fact_declaration)
] @fold

; compound statements
[
  (if_statement)
  (while_statement)
  (foreach_statement)
  (pick_statement)
  (choose_statement)
  (search_statement)
] @fold

; the branches of an if or a choose
(if_statement
  consequence: (block) @fold)

(if_statement
  alternative: (block) @fold)

(choose_statement
  branch: (block) @fold)

; long set literals, finite domains and argument lists
[
  (set_literal)
  (finite_domain)
  (argument_list)
  (parameter_list)
] @fold

; block comments (a line comment never spans two lines)
(comment) @fold
