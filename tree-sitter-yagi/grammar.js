/**
 * Tree-sitter grammar for YAGI (Yet Another Golog Interpreter).
 *
 * The language contract is the project's YAGI language specification, sections 1-7. Node
 * names follow the specification's productions; every child a tool needs is reachable by a
 * field name, so no tool has to count children.
 *
 * Keywords are plain string tokens, not extracted from a `word` token. With `word`, tree-sitter
 * re-classifies a keyword as an identifier wherever the keyword is not valid, and the 0.20
 * runtime that Debian 12 ships does this during error recovery too: after a missing `;` the
 * following `end action` became two identifiers and the rest of the file turned into ERROR.
 * Without `word` the runtime sees `end` and recovers with a single MISSING ";" (README.md,
 * "Keywords"). Longest match still keeps `ending` or `format` whole. A keyword is lexed as an
 * identifier where only an identifier is valid (`fluent if;`), so reserved-word misuse is a
 * semantic check.
 */

/* eslint-disable arrow-parens */
/* eslint-disable camelcase */

const PREC = {
  quantifier: 0, // `such` extends as far to the right as possible
  implies: 1,
  or: 2,
  and: 3,
  not: 4,
  set_operation: 5,
  concatenation: 5,
};

function commaSep1(rule) {
  return seq(rule, repeat(seq(',', rule)));
}

function commaSep(rule) {
  return optional(commaSep1(rule));
}

/**
 * `end` followed by a construct keyword: two tokens, anything may stand between them. Where
 * the closer is absent (the next word closes an enclosing construct, starts a declaration, or
 * the file ends), the external scanner supplies a zero-width `missing_closer` instead, so the
 * damage of a forgotten `end while` stays inside the construct.
 */
function closer($, keyword, unclosed) {
  return choice(seq('end', keyword), alias(unclosed, $.missing_closer));
}

module.exports = grammar({
  name: 'yagi',

  extras: $ => [/[ \t\f\r\n]/, $.comment],

  externals: $ => [
    $._unclosed_action,
    $._unclosed_proc,
    $._unclosed_event,
    $._unclosed_sense,
    $._unclosed_if,
    $._unclosed_while,
    $._unclosed_for,
    $._unclosed_pick,
    $._unclosed_choose,
    $._unclosed_search,
    $._missing_operand,
    $._error_sentinel, // never in a rule: valid only during error recovery
  ],

  supertypes: $ => [
    $._declaration,
    $._statement,
    $._formula,
    $._set_expression,
    $._value_expression,
  ],

  rules: {
    program: $ => repeat($._item),

    _item: $ => choice($._declaration, $._statement, $.include_directive),

    include_directive: $ => seq('@include', field('path', $.string), ';'),

    // ------------------------------------------------------------------ declarations (2-4)

    _declaration: $ => choice(
      $.fluent_declaration,
      $.fact_declaration,
      $.action_declaration,
      $.procedure_declaration,
      $.exogenous_event_declaration,
      $.sense_declaration,
    ),

    fluent_declaration: $ => seq(
      'fluent',
      field('name', $.identifier),
      repeat(field('domain', $.domain)),
      ';',
    ),

    fact_declaration: $ => seq(
      'fact',
      field('name', $.identifier),
      repeat(field('domain', $.domain)),
      ';',
    ),

    domain: $ => seq('[', field('type', choice($.string_domain, $.finite_domain)), ']'),

    string_domain: _ => 'String',

    finite_domain: $ => seq('{', commaSep1(field('element', choice($.string, $.ellipsis))), '}'),

    ellipsis: _ => '...',

    action_declaration: $ => seq(
      'action',
      field('name', $.identifier),
      field('parameters', $.parameter_list),
      optional(seq('external', field('external', $.parameter_list))),
      optional(field('precondition', $.precondition_section)),
      optional(field('effect', $.effect_section)),
      optional(field('signal', $.signal_section)),
      closer($, 'action', $._unclosed_action),
    ),

    precondition_section: $ => seq('precondition', ':', field('condition', $._formula), ';'),

    effect_section: $ => seq('effect', ':', optional(field('body', $.block))),

    signal_section: $ => seq('signal', ':', field('value', $._value_expression), ';'),

    procedure_declaration: $ => seq(
      'proc',
      field('name', $.identifier),
      field('parameters', $.parameter_list),
      optional(field('body', $.block)),
      closer($, 'proc', $._unclosed_proc),
    ),

    exogenous_event_declaration: $ => seq(
      'exogenous-event',
      field('name', $.identifier),
      field('parameters', $.parameter_list),
      optional(field('body', $.block)),
      closer($, 'exogenous-event', $._unclosed_event),
    ),

    sense_declaration: $ => seq(
      'sense',
      field('name', $.identifier),
      field('parameters', $.parameter_list),
      optional(seq('external', field('external', $.parameter_list))),
      field('condition', $._formula),
      closer($, 'sense', $._unclosed_sense),
    ),

    parameter_list: $ => seq('(', commaSep(field('parameter', $.variable)), ')'),

    // ------------------------------------------------------------------ statements (5)

    // Never empty in a valid program (spec 2); the grammar lets a construct's block be
    // absent so that error recovery can resume at its `end`, and tools report the
    // absence as a syntax error.
    block: $ => repeat1($._statement),

    _statement: $ => choice(
      $.call_statement,
      $.fluent_assignment,
      $.variable_assignment,
      $.fluent_query,
      $.test_statement,
      $.if_statement,
      $.while_statement,
      $.foreach_statement,
      $.pick_statement,
      $.choose_statement,
      $.search_statement,
      $.empty_statement,
    ),

    call_statement: $ => seq(
      field('name', $.identifier),
      field('arguments', $.argument_list),
      ';',
    ),

    argument_list: $ => seq('(', commaSep(field('argument', $._value_expression)), ')'),

    fluent_assignment: $ => seq(
      field('name', $.identifier),
      field('operator', choice('=', '+=', '-=')),
      field('value', $._set_expression),
      ';',
    ),

    variable_assignment: $ => seq(
      field('variable', $.variable),
      field('operator', '='),
      field('value', $._value_expression),
      ';',
    ),

    fluent_query: $ => seq(field('name', $.identifier), ';'),

    test_statement: $ => seq('test', field('condition', $._formula), ';'),

    if_statement: $ => seq(
      'if',
      field('condition', $._formula),
      'then',
      optional(field('consequence', $.block)),
      optional(seq('else', optional(field('alternative', $.block)))),
      closer($, 'if', $._unclosed_if),
    ),

    while_statement: $ => seq(
      'while',
      field('condition', $._formula),
      'do',
      optional(field('body', $.block)),
      closer($, 'while', $._unclosed_while),
    ),

    foreach_statement: $ => seq(
      'foreach',
      field('pattern', $.tuple),
      'in',
      field('source', $._set_expression),
      'do',
      optional(field('body', $.block)),
      closer($, 'for', $._unclosed_for),
    ),

    pick_statement: $ => seq(
      'pick',
      field('pattern', $.tuple),
      'from',
      field('source', $._set_expression),
      'such',
      optional(field('body', $.block)),
      closer($, 'pick', $._unclosed_pick),
    ),

    choose_statement: $ => seq(
      'choose',
      optional(field('branch', $.block)),
      repeat1(seq('or', optional(field('branch', $.block)))),
      closer($, 'choose', $._unclosed_choose),
    ),

    search_statement: $ => seq('search', optional(field('body', $.block)), closer($, 'search', $._unclosed_search)),

    empty_statement: _ => ';',

    // ------------------------------------------------------------------ formulas (6)

    _formula: $ => choice(
      $.quantified_formula,
      $.implication,
      $.disjunction,
      $.conjunction,
      $.negation,
      $.parenthesized_formula,
      $.boolean,
      $.membership,
      $.comparison,
    ),

    quantified_formula: $ => prec.right(PREC.quantifier, seq(
      field('quantifier', choice('exists', 'all')),
      field('pattern', $.tuple),
      'in',
      field('source', $._set_expression),
      optional(seq('such', field('condition', $._formula))),
    )),

    implication: $ => prec.right(PREC.implies, seq(
      field('left', $._formula),
      field('operator', 'implies'),
      field('right', $._formula),
    )),

    disjunction: $ => prec.left(PREC.or, seq(
      field('left', $._formula),
      field('operator', 'or'),
      field('right', $._formula),
    )),

    conjunction: $ => prec.left(PREC.and, seq(
      field('left', $._formula),
      field('operator', 'and'),
      field('right', $._formula),
    )),

    negation: $ => prec(PREC.not, seq(field('operator', 'not'), field('operand', $._formula))),

    parenthesized_formula: $ => seq('(', field('formula', $._formula), ')'),

    boolean: _ => choice('true', 'false'),

    membership: $ => seq(field('pattern', $.tuple), 'in', field('source', $._set_expression)),

    comparison: $ => seq(
      field('left', $._operand),
      field('operator', choice('==', '!=', '<=', '>=', '<', '>')),
      field('right', $._operand),
    ),

    _operand: $ => choice($._value_expression, $._set_expression),

    // ------------------------------------------------------------------ sets, tuples, values (7)

    _set_expression: $ => choice(
      prec(1, $.missing_operand),
      $.relation_reference,
      $.set_literal,
      $.tuple,
      $.set_operation,
    ),

    relation_reference: $ => field('name', $.identifier),

    set_operation: $ => prec.left(PREC.set_operation, seq(
      field('left', $._set_expression),
      field('operator', choice('+', '-')),
      field('right', $._set_expression),
    )),

    set_literal: $ => seq('{', commaSep(field('element', choice($.tuple, $.string, $.variable))), '}'),

    tuple: $ => seq('<', commaSep(field('element', choice(
      $.string,
      $.variable,
      $.wildcard,
      $.unknown,
    ))), '>'),

    wildcard: _ => '_',

    unknown: _ => '*',

    _value_expression: $ => choice($.string, $.variable, $.concatenation, $.missing_operand),

    // Zero width, from the external scanner: an operand is required here but absent.
    missing_operand: $ => $._missing_operand,

    concatenation: $ => prec.left(PREC.concatenation, seq(
      field('left', $._value_expression),
      field('operator', '+'),
      field('right', $._value_expression),
    )),

    // ------------------------------------------------------------------ lexical (1)

    identifier: _ => /[A-Za-z][A-Za-z0-9_]*/,

    variable: _ => token(seq('$', /[A-Za-z][A-Za-z0-9_]*/)),

    // No escape sequences: every character but `"` stands for itself, newlines included.
    // A string with no closing quote anywhere after it ends at the end of its line, so the
    // rest of the file still parses; tools report it as unterminated (it does not end in `"`).
    string: _ => token(choice(/"[^"]*"/, /"[^"\n]*/)),

    // Likewise an unterminated `/*` (no `*/` anywhere after it) ends at the end of its line.
    comment: _ => token(choice(
      seq('//', /[^\n]*/),
      seq('/*', /[^*]*\*+([^/*][^*]*\*+)*/, '/'),
      seq('/*', /([^*\n]|\*+[^*/\n])*\**/),
    )),
  },
});
