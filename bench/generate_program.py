#!/usr/bin/env python3
"""Generates a large, syntactically valid YAGI program for the parse benchmark.

The program is a sequence of "modules", each a small robot domain in the style of the
published YAGI examples (RoboCup Logistics League, blocks world): relation declarations with
finite domains and `...` ranges, top-level fact initialisations, primitive and setting
actions, exogenous events and procedures mixing if/while/foreach/pick/choose/search, with
doc comments and block comments. Names get a module suffix so that nothing is redeclared,
and tuples always have the arity of the relation they are matched against, so the output is
also plausible beyond the grammar.

The output has exactly --lines lines and depends only on --seed (Python's random.Random is
stable across versions for the calls used here).

Usage: generate_program.py [--lines N] [--seed S] [-o FILE]
"""

import argparse
import random
import sys

INDENT = "  "


def _range(prefix, first, last, width=0):
    """The values a range `{"<prefix><first>", ..., "<prefix><last>"}` stands for (spec 3:
    the endpoints are written, `...` is everything strictly between; leading zeros pad)."""
    return [f"{prefix}{k:0{width}d}" for k in range(first, last + 1)]


# Finite domains, as (kind, parameters); Generator.domain() turns one into the declaration
# text and the expanded values.
DOMAIN_TEMPLATES = [
    ("range", ("M", 1, 24, 0)),
    ("range", ("P", 1, 12, 2)),
    ("range", ("Z", 1, 16, 2)),
    ("range", ("S", 0, 9, 0)),
    ("mixed", (("M", 1, 6, 0), ["BS", "DS", "RS1", "RS2"])),
    ("enum", ["RED", "YELLOW", "GREEN"]),
    ("enum", ["ON", "OFF", "BLINK"]),
    ("enum", ["SETUP", "EXPLORATION", "PRODUCTION", "POST_GAME"]),
    ("enum", ["CYAN", "MAGENTA"]),
    ("robots", None),
]

RELATION_NAMES = [
    "at", "holding", "light", "order", "phase", "stock", "delivered", "machine", "product",
    "robot", "zone", "explored", "reported", "prepared", "busy", "capacity", "ring_color",
    "cap_station", "base_station", "blocked", "visited", "scheduled", "gate", "team_color",
]

ACTION_NAMES = [
    "goto", "pick_up", "put_down", "prepare", "report", "explore", "deliver", "retrieve",
    "mount_cap", "mount_ring", "discard", "wait_for", "announce", "move_to", "grab", "release",
]

PROC_NAMES = [
    "produce", "explore_zones", "fulfil_order", "recover", "patrol", "main_loop", "plan_route",
    "handle_failure", "serve", "clean_up", "restock", "schedule",
]

EVENT_NAMES = ["phase_changed", "machine_broken", "order_arrived", "light_changed"]

SIGNAL_WORDS = ["goto", "grab", "put", "prepare", "report", "explore", "send", "retrieve"]

COMMENT_WORDS = (
    "the robot must know where every product is before it plans the next delivery; "
    "machines report their lights only when asked, and a broken machine stays broken "
    "until the referee box resets it. keep the order of effects: remove first, then add"
).split()

FREE_STRINGS = ["1000", "0", "ok", "failed", "-3", "42", "north", "south", "ready", "none"]


class Relation:
    def __init__(self, name, kind, columns, decl):
        self.name = name
        self.kind = kind  # "fluent" or "fact"
        self.columns = columns  # one list of values per column; None means String
        self.decl = decl  # the declaration line

    @property
    def arity(self):
        return len(self.columns)


class Callable:
    def __init__(self, name, params):
        self.name = name
        self.params = params  # parameter names without `$`


class Generator:
    def __init__(self, seed):
        self.rng = random.Random(seed)
        self.module = 0
        self.relations = []  # of the current module
        self.callables = []  # of the current module, plus earlier procedures
        self.earlier_procs = []
        self.fresh = 0

    # ------------------------------------------------------------------ helpers

    def chance(self, p):
        return self.rng.random() < p

    def pick(self, seq):
        return self.rng.choice(seq)

    def fresh_var(self, base="v"):
        self.fresh += 1
        return f"{base}{self.fresh % 100}"

    def suffix(self, name):
        return f"{name}_{self.module}"

    def comment_text(self, words_min=4, words_max=12):
        n = self.rng.randint(words_min, words_max)
        start = self.rng.randrange(len(COMMENT_WORDS) - n)
        return " ".join(COMMENT_WORDS[start:start + n])

    def value_for(self, column):
        values = column if column is not None else FREE_STRINGS
        return f'"{self.pick(values)}"'

    # ------------------------------------------------------------------ declarations

    def domain(self):
        kind, params = self.pick(DOMAIN_TEMPLATES)
        if kind == "range":
            prefix, first, last, width = params
            last = self.rng.randint(first + 2, last)
            lo, hi = f"{prefix}{first:0{width}d}", f"{prefix}{last:0{width}d}"
            return f'{{"{lo}", ..., "{hi}"}}', _range(prefix, first, last, width)
        if kind == "mixed":
            (prefix, first, last, width), extra = params
            lo, hi = f"{prefix}{first:0{width}d}", f"{prefix}{last:0{width}d}"
            text = ", ".join([f'"{lo}"', "...", f'"{hi}"'] + [f'"{e}"' for e in extra])
            return "{" + text + "}", _range(prefix, first, last, width) + extra
        if kind == "enum":
            return "{" + ", ".join(f'"{e}"' for e in params) + "}", list(params)
        n = self.rng.randint(2, 5)
        if n >= 3 and self.chance(0.5):
            return f'{{"R1", ..., "R{n}"}}', _range("R", 1, n)
        values = [f"R{k}" for k in range(1, n + 1)]
        return "{" + ", ".join(f'"{v}"' for v in values) + "}", values

    def relation_decl(self, name, kind):
        arity = self.pick([0, 1, 1, 2, 2, 2, 3])
        columns, groups = [], []
        for _ in range(arity):
            if self.chance(0.15):
                columns.append(None)
                groups.append("[String]")
            else:
                text, values = self.domain()
                columns.append(values)
                groups.append(f"[{text}]")
        decl = f"{kind} {name}{''.join(groups)};"
        return Relation(name, kind, columns, decl)

    def declarations(self):
        lines = [f"// Relations of module {self.module}."]
        names = self.rng.sample(RELATION_NAMES, self.rng.randint(4, 7))
        for base in names:
            kind = "fact" if self.chance(0.35) else "fluent"
            rel = self.relation_decl(self.suffix(base), kind)
            self.relations.append(rel)
            if self.chance(0.3):
                lines.append(f"// {self.comment_text()}")
            lines.append(rel.decl)
        # Every module needs something to assign in bodies.
        if not self.fluents():
            rel = self.relation_decl(self.suffix("state"), "fluent")
            self.relations.append(rel)
            lines.append(rel.decl)
        return lines

    def fluents(self):
        return [r for r in self.relations if r.kind == "fluent"]

    def facts(self):
        return [r for r in self.relations if r.kind == "fact"]

    # ------------------------------------------------------------------ tuples, sets, values

    def tuple_of(self, rel, scope, bind=None, wildcard=0.2):
        """A pattern for `rel`: constants, variables in scope, `_` and new variables."""
        elems = []
        for column in rel.columns:
            r = self.rng.random()
            if bind is not None and r < 0.45:
                var = self.fresh_var(self.pick(["x", "m", "p", "r"]))
                bind.append(var)
                elems.append(f"${var}")
            elif scope and r < 0.65:
                elems.append(f"${self.pick(scope)}")
            elif r < 0.65 + wildcard:
                elems.append("_")
            else:
                elems.append(self.value_for(column))
        return "<" + ", ".join(elems) + ">"

    def ground_tuple(self, rel, scope, wildcard=0.0):
        elems = []
        for column in rel.columns:
            r = self.rng.random()
            if scope and r < 0.4:
                elems.append(f"${self.pick(scope)}")
            elif column is not None and r < 0.4 + wildcard:
                elems.append("_")
            else:
                elems.append(self.value_for(column))
        return "<" + ", ".join(elems) + ">"

    def set_literal(self, rel, scope, wildcard=0.0):
        count = self.rng.randint(0 if rel.arity else 1, 3)
        elems = [self.ground_tuple(rel, scope, wildcard) for _ in range(count)]
        if rel.arity == 1 and elems and "<_>" not in elems and self.chance(0.3):
            # Paper shorthand: a bare value is the unary tuple (`_` is not a value).
            elems = [e[1:-1] for e in elems]
        return "{" + ", ".join(elems) + "}"

    def set_expr(self, rel, scope, wildcard=0.0):
        """A set expression with the arity of `rel`."""
        r = self.rng.random()
        if r < 0.45:
            return self.set_literal(rel, scope, wildcard)
        if r < 0.65 and rel.arity > 0:
            return self.ground_tuple(rel, scope, wildcard)  # singleton shorthand
        if r < 0.8:
            others = [o for o in self.relations if o.arity == rel.arity]
            return self.pick(others).name
        return f"{rel.name} {self.pick(['+', '-'])} {self.set_literal(rel, scope, wildcard)}"

    def value_expr(self, scope, parts=None):
        parts = parts or self.rng.randint(1, 3)
        out = []
        for _ in range(parts):
            if scope and self.chance(0.5):
                out.append(f"${self.pick(scope)}")
            else:
                out.append(f'"{self.pick(FREE_STRINGS + SIGNAL_WORDS)}"')
        return " + ".join(out)

    # ------------------------------------------------------------------ formulas (spec 6)

    # Binding strength, tightest last, as in the grammar: used to parenthesise only where the
    # intended tree needs it (plus, sometimes, where the original style would).
    PREC = {"quant": 0, "implies": 1, "or": 2, "and": 3, "not": 4, "atom": 5}

    def atom(self, scope):
        r = self.rng.random()
        if r < 0.4:
            rel = self.pick(self.relations)
            return f"{self.tuple_of(rel, scope)} in {rel.name}"
        if r < 0.7 and scope:
            op = self.pick(["==", "!=", "==", "<", "<=", ">", ">="])
            left = f"${self.pick(scope)}"
            right = f"${self.pick(scope)}" if self.chance(0.3) else f'"{self.pick(FREE_STRINGS)}"'
            return f"{left} {op} {right}"
        if r < 0.9:
            rel = self.pick(self.relations)
            op = self.pick(["==", "!=", "<=", ">="])
            if self.chance(0.5):
                return f"{rel.name} {op} {{}}"
            return f"{self.set_literal(rel, scope)} {op} {rel.name}"
        return self.pick(["true", "false"])

    def formula(self, scope, depth=0):
        """Returns (text, precedence of its top operator)."""
        r = self.rng.random()
        # Mostly short conditions, now and then a long one, as in hand-written domains.
        if depth >= 3 or r < 0.35 + 0.2 * depth:
            return self.atom(scope), self.PREC["atom"]
        if r < 0.45:
            operand, prec = self.formula(scope, depth + 1)
            return f"not {self.wrap(operand, prec, self.PREC['not'])}", self.PREC["not"]
        if r < 0.6:
            rel = self.pick(self.relations)
            bound = []
            pattern = self.tuple_of(rel, scope, bind=bound)
            text = f"{self.pick(['exists', 'all'])} {pattern} in {rel.name}"
            if self.chance(0.75):
                body, _ = self.formula(scope + bound, depth + 1)
                text += f" such {body}"
            return text, self.PREC["quant"]
        op = self.pick(["and", "and", "or", "or", "implies"])
        mine = self.PREC[op]
        left, lp = self.formula(scope, depth + 1)
        right, rp = self.formula(scope, depth + 1)
        # A quantifier on the left would swallow the rest (`such` extends to the right).
        left = self.wrap(left, lp, mine + (1 if op == "implies" else 0), force=lp == 0)
        right = self.wrap(right, rp, mine + (0 if op == "implies" else 1))
        return f"{left} {op} {right}", mine

    def wrap(self, text, prec, needed, force=False):
        if force or prec < needed or (prec < self.PREC["atom"] and self.chance(0.2)):
            return f"({text})"
        return text

    def condition(self, scope):
        text, _ = self.formula(scope)
        if self.chance(0.4):
            return f"({text})"  # the original implementation's mandatory parentheses
        return text

    # ------------------------------------------------------------------ statements (spec 5)

    def block(self, scope, depth, effect, count=None):
        count = count or self.rng.randint(1, 3)
        lines = []
        for _ in range(count):
            lines += self.statement(scope, depth, effect)
        return lines

    def statement(self, scope, depth, effect):
        """Lines of one statement at indentation `depth`. Effect blocks allow only
        assignments, if, foreach and pick (spec section 4)."""
        pad = INDENT * depth
        kinds = ["assign", "assign", "var", "if", "foreach", "pick"]
        if not effect:
            kinds += ["call", "call", "call", "test", "while", "choose", "search"]
        if depth >= 4:
            kinds = ["assign", "var"] + ([] if effect else ["call", "test"])
        kind = self.pick(kinds)
        if kind == "assign":
            rel = self.pick(self.fluents())
            op = self.pick(["=", "+=", "+=", "-="])
            wildcard = 0.3 if op == "-=" else 0.0
            return [f"{pad}{rel.name} {op} {self.set_expr(rel, scope, wildcard)};"]
        if kind == "var":
            var = self.fresh_var("tmp")
            scope.append(var)
            return [f"{pad}${var} = {self.value_expr(scope[:-1])};"]
        if kind == "call":
            if not self.callables:
                return [f"{pad}test {self.atom(scope)};"]
            callee = self.pick(self.callables)
            args = [self.value_expr(scope, 1) for _ in callee.params]
            return [f"{pad}{callee.name}({', '.join(args)});"]
        if kind == "test":
            return [f"{pad}test {self.formula(scope)[0]};"]
        if kind == "if":
            lines = [f"{pad}if {self.condition(scope)} then"]
            lines += self.block(list(scope), depth + 1, effect)
            if self.chance(0.4):
                lines.append(f"{pad}else")
                lines += self.block(list(scope), depth + 1, effect)
            lines.append(f"{pad}end if" + (";" if self.chance(0.05) else ""))
            return lines
        if kind == "while":
            lines = [f"{pad}while {self.condition(scope)} do"]
            lines += self.block(list(scope), depth + 1, effect)
            return lines + [f"{pad}end while"]
        if kind in ("foreach", "pick"):
            rel = self.pick([r for r in self.relations if r.arity > 0])
            bound = []
            pattern = self.tuple_of(rel, scope, bind=bound)
            inner = scope + bound
            if kind == "foreach":
                lines = [f"{pad}foreach {pattern} in {rel.name} do"]
                lines += self.block(inner, depth + 1, effect)
                return lines + [f"{pad}end for"]
            source = rel.name if self.chance(0.7) else self.set_expr(rel, scope)
            lines = [f"{pad}pick {pattern} from {source} such"]
            lines += self.block(inner, depth + 1, effect)
            return lines + [f"{pad}end pick"]
        if kind == "choose":
            lines = [f"{pad}choose"]
            for i in range(self.rng.randint(2, 3)):
                if i:
                    lines.append(f"{pad}or")
                lines += self.block(list(scope), depth + 1, effect)
            return lines + [f"{pad}end choose"]
        # search
        lines = [f"{pad}search"]
        lines += self.block(list(scope), depth + 1, effect, self.rng.randint(2, 4))
        return lines + [f"{pad}end search"]

    # ------------------------------------------------------------------ callables (spec 4)

    def params(self, n):
        names = self.rng.sample(["from", "to", "m", "p", "r", "color", "zone", "o", "side"], n)
        return names

    def action(self):
        name = self.suffix(self.pick(ACTION_NAMES)) + f"_{len(self.callables)}"
        params = self.params(self.rng.randint(0, 3))
        external = self.params(self.rng.randint(1, 2)) if self.chance(0.2) else []
        external = [f"{e}_ext" for e in external]
        head = f"action {name}({', '.join('$' + p for p in params)})"
        if external:
            head += f" external ({', '.join('$' + e for e in external)})"
        lines = []
        if self.chance(0.6):
            lines.append(f"// {self.comment_text()}")
        lines.append(head)
        if self.chance(0.8):
            lines.append(f"precondition: {self.formula(list(params))[0]};")
        if external or self.chance(0.85):
            lines.append("effect:")
            count = self.rng.randint(1, 4)
            lines += self.block(list(params + external), 1, effect=True, count=count)
        if external or self.chance(0.8):
            word = f'"{self.pick(SIGNAL_WORDS)} "'
            rest = " + \" \" + ".join("$" + p for p in params)
            lines.append(f"signal: {word}{' + ' + rest if rest else ''};")
        lines.append("end action")
        self.callables.append(Callable(name, params))
        return lines

    def event(self):
        name = self.suffix(self.pick(EVENT_NAMES))
        params = self.params(self.rng.randint(0, 2))
        lines = [f"exogenous-event {name}({', '.join('$' + p for p in params)})"]
        lines += self.block(list(params), 1, effect=True, count=self.rng.randint(1, 3))
        return lines + ["end exogenous-event"]

    def procedure(self, index):
        name = self.suffix(self.pick(PROC_NAMES)) + f"_{index}"
        params = self.params(self.rng.randint(0, 2))
        lines = []
        if self.chance(0.5):
            lines.append(f"// {self.comment_text()}")
            lines.append(f"// {self.comment_text()}")
        lines.append(f"proc {name}({', '.join('$' + p for p in params)})")
        lines += self.block(list(params), 1, effect=False, count=self.rng.randint(2, 5))
        lines.append("end proc")
        callee = Callable(name, params)
        self.callables.append(callee)
        self.earlier_procs.append(callee)
        return lines

    def initialisation(self):
        lines = []
        for rel in self.facts() + self.fluents()[:1]:
            if rel.arity and any(c is not None for c in rel.columns) and self.chance(0.3):
                # `_` fills the column from its domain (spec 7).
                elems = ", ".join("_" if c is not None else self.value_for(c) for c in rel.columns)
                lines.append(f"{rel.name} += {{<{elems}>}};")
            else:
                lines.append(f"{rel.name} = {self.set_literal(rel, [])};")
        return lines

    # ------------------------------------------------------------------ program

    def next_module(self):
        """The items of one module, each a list of lines."""
        self.module += 1
        self.relations = []
        # Later modules may call a few earlier procedures.
        self.callables = self.rng.sample(self.earlier_procs, min(2, len(self.earlier_procs)))
        items = [[f"// ---- module {self.module} " + "-" * 60]]
        items.append(self.declarations())
        items.append(self.initialisation())
        for _ in range(self.rng.randint(2, 5)):
            items.append(self.action())
        if self.chance(0.5):
            items.append(self.event())
        if self.chance(0.3):
            items.append(["/*", f" * {self.comment_text()}", f" * {self.comment_text()}", " */"])
        for index in range(self.rng.randint(1, 3)):
            items.append(self.procedure(index))
        if self.chance(0.5):
            items.append(self.top_level_call())
        return items

    def top_level_call(self):
        callee = self.callables[-1]
        args = ", ".join(f'"{self.pick(FREE_STRINGS)}"' for _ in callee.params)
        return [f"{callee.name}({args});"]

    def filler(self):
        """A one-line item, to make the line count exact."""
        if self.relations and self.chance(0.5):
            rel = self.pick(self.relations)
            return f"{rel.name};"  # fluent query: print the relation
        return f"// {self.comment_text(3, 8)}"


def generate(lines, seed):
    gen = Generator(seed)
    out = []
    while True:
        items = gen.next_module()
        for item in items:
            needed = len(item) + (1 if out else 0)  # a blank line separates items
            if len(out) + needed > lines:
                while len(out) < lines:
                    out.append(gen.filler())
                return "\n".join(out) + "\n"
            if out:
                out.append("")
            out += item


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--lines", type=int, default=10000, help="number of lines (default 10000)")
    parser.add_argument("--seed", type=int, default=1, help="random seed (default 1)")
    parser.add_argument("-o", "--output", help="output file (default: standard output)")
    args = parser.parse_args()
    if args.lines < 1:
        parser.error("--lines must be at least 1")
    text = generate(args.lines, args.seed)
    if args.output:
        with open(args.output, "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
