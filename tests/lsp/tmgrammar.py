#!/usr/bin/env python3
"""Checks the VS Code extension's TextMate grammar (compiler/lsp/vscode/syntaxes/) without
Node: the grammar's regexes are kept in the subset Oniguruma and Python's `re` share, so this
script compiles every one of them and runs the grammar with a small TextMate tokenizer (match,
begin/end, captures, includes; the end pattern tried before the inner ones, as VS Code does).
Then, over every example and stdlib module, it lexes the text independently (the lexer rules of
grammar/Culture.g4: comments, strings, names, numbers) and requires:
  - every character of a comment to be scoped comment.*, of a string string.*;
  - every reserved word of Culture.g4 (read from the .g4 file, so a new keyword fails here
    until the grammar has it) to be scoped as a keyword, storage type or language constant;
  - every contextual keyword (the words Culture.g4's `name` rule accepts as names) to be scoped
    as a keyword exactly where it acts as one, as `role()` reads the token stream by the
    grammar's name slots (`feature cost: int 0..9 cost 2`: a name, then a keyword), and each
    one to be seen as a keyword somewhere in the files (so a new contextual keyword fails until
    the TextMate grammar has it and a file uses it);
  - every feature option word (`label`, `unit`, `phrase`: read from the AST builder, which
    checks them, so a new one fails here until the grammar has it) to be scoped as a keyword
    exactly where a feature option's string follows it, its strings (one or two) scoped string,
    and each to be seen as a keyword somewhere in the files;
  - no other name to be scoped as a keyword; every number to be constant.numeric.
Some lines where option words are names and keywords side by side are checked word by word
(OPTION_LINES). It also checks the package.json contributions point at files that exist, and that the other
editors' keyword lists (the language server's completion, the playground's highlighter) hold
every keyword and option word.

  tmgrammar.py [REPO]
"""
import json
import pathlib
import re
import sys

REPO = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parents[2]).resolve()
EXT = REPO / "compiler" / "lsp" / "vscode"
KEYWORD_SCOPES = ("keyword.", "storage.type.", "constant.language.", "variable.language.")


class Grammar:
    def __init__(self, data):
        self.repository = data.get("repository", {})
        self.top = data["patterns"]
        self.cache = {}
        self.count = 0
        for rule in self.walk(data):
            for key in ("match", "begin", "end"):
                if key in rule:
                    self.regex(rule[key])
                    self.count += 1

    def walk(self, node):
        if isinstance(node, dict):
            yield node
            for value in node.values():
                yield from self.walk(value)
        elif isinstance(node, list):
            for value in node:
                yield from self.walk(value)

    def regex(self, pattern):
        if pattern not in self.cache:
            try:
                self.cache[pattern] = re.compile(pattern)
            except re.error as e:
                raise SystemExit(f"the grammar's regex {pattern!r} does not compile: {e}")
        return self.cache[pattern]

    def expand(self, patterns):
        """The rules of a pattern list with includes resolved, in order."""
        out = []
        for rule in patterns:
            if "include" in rule:
                ref = rule["include"]
                if ref == "$self":
                    out += self.expand(self.top)
                elif ref.startswith("#"):
                    target = self.repository[ref[1:]]
                    out += self.expand(target["patterns"]) if "patterns" in target and \
                        "begin" not in target and "match" not in target else [target]
                else:
                    raise SystemExit(f"unsupported include {ref}")
            elif "patterns" in rule and "begin" not in rule and "match" not in rule:
                out += self.expand(rule["patterns"])
            else:
                out.append(rule)
        return out

    def tokenize(self, text):
        """One scope list per character of the text (newlines get the enclosing scopes)."""
        scopes = []
        stack = []  # (begin/end rule, the scopes inside it)
        for line in text.split("\n"):
            line_scopes = [None] * len(line)
            pos = 0
            seen = set()  # (position, depth): a zero-length match may not repeat in place
            while pos <= len(line):
                base = stack[-1][1] if stack else ["source.culture"]
                rules = self.expand(stack[-1][0].get("patterns", []) if stack else self.top)
                best, best_rule = None, None
                if stack:  # the end pattern first: it wins ties
                    best = self.regex(stack[-1][0]["end"]).search(line, pos)
                    best_rule = "end" if best else None
                for rule in rules:
                    m = self.regex(rule.get("match") or rule["begin"]).search(line, pos)
                    if m and (best is None or m.start() < best.start()):
                        best, best_rule = m, rule
                if best is None or (best.start(), len(stack)) in seen:
                    for i in range(pos, len(line)):
                        line_scopes[i] = base
                    break
                if best.end() == best.start():
                    seen.add((best.start(), len(stack)))
                for i in range(pos, best.start()):
                    line_scopes[i] = base
                if best_rule == "end":
                    rule, _ = stack.pop()
                    outer = stack[-1][1] if stack else ["source.culture"]
                    self.paint(line_scopes, best, outer + ([rule["name"]] if "name" in rule else []),
                               rule.get("endCaptures", rule.get("captures", {})))
                elif "match" in best_rule:
                    self.paint(line_scopes, best, base + ([best_rule["name"]] if "name" in best_rule else []),
                               best_rule.get("captures", {}))
                else:
                    inner = base + ([best_rule["name"]] if "name" in best_rule else [])
                    self.paint(line_scopes, best, inner,
                               best_rule.get("beginCaptures", best_rule.get("captures", {})))
                    stack.append((best_rule, inner + ([best_rule["contentName"]]
                                                      if "contentName" in best_rule else [])))
                pos = best.end()
            scopes += line_scopes + [stack[-1][1] if stack else ["source.culture"]]
        return scopes[:len(text)]

    @staticmethod
    def paint(line_scopes, m, scopes, captures):
        for i in range(m.start(), m.end()):
            line_scopes[i] = scopes
        for group, capture in captures.items():
            g = int(group)
            if m.group(g) is not None and "name" in capture:
                for i in range(m.start(g), m.end(g)):
                    line_scopes[i] = scopes + [capture["name"]]


def culture_keywords():
    """(reserved, contextual): the keywords of Culture.g4, split by its `name` rule."""
    g4 = (REPO / "grammar" / "Culture.g4").read_text()
    tokens = dict(re.findall(r"^([A-Z_]+)\s*:\s*'([a-z_]+)'\s*;", g4, re.M))
    if len(tokens) < 30:
        raise SystemExit(f"found only {len(tokens)} keywords in Culture.g4: has its layout changed?")
    rule = re.search(r"^name\s*:(.*?);", g4, re.M | re.S)
    if rule is None or "IDENT" not in rule.group(1):
        raise SystemExit("no `name : IDENT | ...` rule in Culture.g4: has its layout changed?")
    contextual = {tokens[t] for t in re.findall(r"[A-Z_]+", rule.group(1)) if t in tokens}
    return set(tokens.values()) - contextual, contextual


OPERATOR_WORDS = {"and", "or", "not", "implies", "in", "if", "then", "else"}
DECLARATIONS = {"culture", "module", "import", "accounting", "type", "feature", "motion",
                "argument", "template", "def", "agent"}
# What may come after these, when they act as keywords, is a name (or an expression).
NAME_AFTER_KEYWORD = DECLARATIONS | {"default", "attacks", "except", "require", "uniform"}
# The words of an expectation (`expect a vs b under s budget 3: a wins by X, convinced`), keywords
# only inside one (expect_spans) and outside its name slots.
EXPECT_WORDS = {"vs", "under", "wins", "by", "convinced", "conceded"}
NAME_AFTER_EXPECT_WORD = {"expect", "vs", "under", "by", "motion"}
NAME_AFTER_PUNCTUATION = {".", ",", "(", "=", ":", "~", "..", "==", "!=", "<", "<=", ">", ">=",
                          "+", "-", "*", "/", "%"}


def option_words():
    """The feature option words (`label "..."`): IDENT STRING in Culture.g4, whose word the AST
    builder checks (compiler/syntax/src/transform_decl.cpp, transformTextOption)."""
    source = (REPO / "compiler" / "syntax" / "src" / "transform_decl.cpp").read_text()
    body = re.search(r"void Transformer::transformTextOption\(.*?\n}\n", source, re.S)
    words = set(re.findall(r'word == "([a-z_]+)"', body.group(0) if body else ""))
    if not {"label", "unit", "phrase"} <= words:
        raise SystemExit(f"found the option words {sorted(words)} in transformTextOption: has "
                         f"its layout changed?")
    return words


# Lines where option words are names and keywords side by side, and options whose string is on
# the next line: each word with the scope it must have (the innermost one), in order; words not
# listed are not checked.
OPTION_LINES = [
    ('feature phrase: bool default false phrase "I have a phrase.", "I have no phrase."',
     [("phrase", "variable.other.property"), ("phrase", "keyword.other"),
      ('"I have a phrase."', "string.quoted"), ('"I have no phrase."', "string.quoted")]),
    ('feature unit: int 0..9 label "unit" unit "unit", "units"',
     [("unit", "variable.other.property"), ("label", "keyword.other"), ('"unit"', "string.quoted"),
      ("unit", "keyword.other"), ('"unit"', "string.quoted"), ('"units"', "string.quoted")]),
    ('argument A "a" { fact: self.phrase and other.label attacks phrase }',
     [("phrase", "variable.other.property"), ("label", "variable.other.property"),
      ("phrase", "")]),
    # The option's string on the next line: still the option (the grammar's feature block).
    ('feature siren: bool default false phrase\n    "My siren is on.", "My siren is off."\nagent a { siren = true }',
     [("phrase", "keyword.other"), ('"My siren is on."', "string.quoted"),
      ('"My siren is off."', "string.quoted"), ("agent", "keyword.declaration")]),
    ('feature phrase: bool\n// a comment\nargument A "a" { fact: self.phrase attacks M }\nfeature unit: int 0..3 unit\n  "unit", "units"',
     [("phrase", "variable.other.property"), ("comment", "comment."), ("phrase", "variable.other.property"),
      ("unit", "variable.other.property"), ("unit", "keyword.other"), ('"units"', "string.quoted")]),
    ('    phrase "I have an \\"emergency\\" flag.", "I have none."',
     [("phrase", "keyword.other"), ('"I have an ', "string.quoted"),
      ('"I have none."', "string.quoted")]),
]


def check_option_lines(grammar, failures):
    for line, expected in OPTION_LINES:
        scopes = grammar.tokenize(line)
        pos = 0
        for word, scope in expected:
            at = line.find(word, pos)
            if at < 0:
                raise SystemExit(f"OPTION_LINES: `{word}` not in {line!r}")
            pos = at + len(word)
            got = [(s or [""])[-1] for s in scopes[at:pos]]
            ok = all(g.startswith(scope) for g in got) if scope else \
                all(g.startswith(("source.", "entity.", "variable.")) or g == "" for g in got)
            if not ok:
                failures.append(f"{line!r}: `{word}` at column {at + 1} scoped {got[0]}, not "
                                f"{scope or 'a name'}")


def role(tokens, i, reserved, contextual, memo):
    """Whether tokens[i] (a word) acts as a keyword: the grammar's name slots, read off the
    neighbouring tokens. tokens are (kind, text, first_on_line, offset)."""
    if i in memo:
        return memo[i]
    kind, w, first, _ = tokens[i]
    get = lambda j: tokens[j][1] if 0 <= j < len(tokens) else ""
    is_num = lambda t: t[:1].isdigit()
    is_word = lambda t: (t[:1].isalpha() or t[:1] == "_") and t not in OPERATOR_WORDS
    p, n, n2 = get(i - 1), get(i + 1), get(i + 2)
    in_expect = i in memo.get("in_expect", ())
    if w in reserved:
        out = True
    elif in_expect and w in EXPECT_WORDS | {"motion", "budget"} and w in contextual:
        prev_is_slot = p in NAME_AFTER_EXPECT_WORD and role(tokens, i - 1, reserved, contextual, memo)
        after_under = get(i - 2) == "under" and role(tokens, i - 2, reserved, contextual, memo)
        if w in ("convinced", "conceded"):
            out = p == "," and n != "="
        elif p == "." or p in NAME_AFTER_PUNCTUATION or prev_is_slot or n == "=":
            out = False
        elif w == "budget":
            out = is_num(n) or n == "-" or is_word(n)
        elif w in ("motion", "by"):
            out = is_word(n)
        else:
            out = not (after_under and w != "wins" and n not in (":",))
    elif w not in contextual:
        out = False
    elif p == ".":
        out = False
    elif w in ("hypothesis", "fact") and n == ":":
        out = not (is_num(n2) and p in ("{", ","))  # else a weight `{ fact: 3 }`
    elif w == "feature" and p == ":" and n in (",", ")"):
        out = True  # the parameter kind
    elif w in ("hypothesis", "fact") and (is_num(n) or n == "-") and p in ("cost", ","):
        out = True  # `cost hypothesis 1, fact 2`
    elif w == "uniform" and p == "~" and (is_num(n) or n == "-" or is_word(n)) and get(i + 2) != "~":
        out = True
    elif p in NAME_AFTER_PUNCTUATION or p in OPERATOR_WORDS or \
            (p in NAME_AFTER_KEYWORD and role(tokens, i - 1, reserved, contextual, memo)):
        out = False
    elif w == "expect":
        out = first and (is_word(n) or n.startswith('"') or n == "{")
    elif w in DECLARATIONS:
        out = first and is_word(n)
    elif w == "population":
        out = n == "{"
    elif w == "budget":
        out = is_num(n) or (n == "-" and is_num(n2))
    elif w == "cost":
        out = is_num(n) or n in ("-", "hypothesis")
    elif w == "hypothesis":
        out = n.startswith('"')
    elif w in ("default", "uniform"):
        out = is_num(n) or n == "-" or is_word(n)
    elif w in ("attacks", "except", "require"):
        out = is_word(n) or (w == "require" and (is_num(n) or n in ("-", "(", "not", "if")))
    else:
        out = False
    memo[i] = out
    return out


def expect_spans(tokens):
    """The indexes of the tokens of expectations: from an `expect` that begins a line (before a
    name, a string or `{`) to the next declaration's first word at the start of a line."""
    inside, out = False, set()
    starts = DECLARATIONS | {"population", "budget", "expect"}
    for i, (kind, w, first, _) in enumerate(tokens):
        n = tokens[i + 1][1] if i + 1 < len(tokens) else ""
        if first and w in starts:
            inside = w == "expect" and (n[:1].isalpha() or n[:1] in ('"', "{", "_"))
            if inside:
                continue
        if inside:
            out.add(i)
    return out


TOKEN = re.compile(r'(?P<line_comment>//[^\n]*)|(?P<block_comment>/\*.*?(\*/|\Z))|'
                   r'(?P<string>"(\\[^\r\n]|[^"\\\r\n])*"?)|(?P<name>[A-Za-z_][A-Za-z0-9_]*)|'
                   r'(?P<number>[0-9]+(\.[0-9]+)?)|(?P<other>.)', re.S)


def check_file(grammar, path, keywords, failures, seen):
    reserved, contextual, options = keywords
    text = path.read_text(encoding="utf-8")
    scopes = grammar.tokenize(text)
    where = lambda i: f"{path.relative_to(REPO)}:{text.count(chr(10), 0, i) + 1}"
    matches = list(TOKEN.finditer(text))
    tokens, index = [], {}  # the significant tokens, for role()
    for m in matches:
        if m.lastgroup in ("name", "number", "string") or (m.lastgroup == "other" and not m.group().isspace()):
            line_start = text.rfind("\n", 0, m.start()) + 1
            word = m.group()
            if m.lastgroup == "other" and tokens and tokens[-1][1] + word in ("==", "!=", "<=", ">=", ".."):
                tokens[-1] = ("other", tokens[-1][1] + word, tokens[-1][2], tokens[-1][3])
                continue
            index[m.start()] = len(tokens)
            tokens.append((m.lastgroup, word, text[line_start:m.start()].strip() == "", m.start()))
    memo = {"in_expect": expect_spans(tokens)}
    for m in matches:
        kind, start, end = m.lastgroup, m.start(), m.end()
        word = m.group()
        span = [s or [] for s in scopes[start:end]]
        innermost = [s[-1] if s else "" for s in span]
        if kind in ("line_comment", "block_comment"):
            if not all(any(x.startswith("comment.") for x in s) for s, c in zip(span, word) if c != "\n"):
                failures.append(f"{where(start)}: comment `{word[:30]}` not scoped comment")
        elif kind == "string":
            if not all(any(x.startswith("string.") for x in s) for s in span):
                failures.append(f"{where(start)}: string {word[:30]} not scoped string")
        elif kind == "name":
            is_keyword = innermost[0].startswith(KEYWORD_SCOPES)
            if word in reserved and not is_keyword:
                failures.append(f"{where(start)}: keyword `{word}` scoped {innermost[0] or 'nothing'}")
            elif word in contextual:
                acts = role(tokens, index[start], reserved, contextual, memo)
                if acts:
                    seen.add(word)
                if acts != is_keyword:
                    failures.append(f"{where(start)}: contextual keyword `{word}` acts as a "
                                    f"{'keyword' if acts else 'name'} but is scoped "
                                    f"{innermost[0] or 'nothing'}")
            elif word in options:
                i = index[start]
                acts = i + 1 < len(tokens) and tokens[i + 1][0] == "string" and \
                    (i == 0 or tokens[i - 1][1] != ".")
                if acts:
                    seen.add(word)
                    option_strings(tokens, i, scopes, where, failures)
                if acts != is_keyword:
                    failures.append(f"{where(start)}: option word `{word}` acts as a "
                                    f"{'keyword' if acts else 'name'} but is scoped "
                                    f"{innermost[0] or 'nothing'}")
            elif word not in reserved and innermost[0].startswith("keyword."):
                failures.append(f"{where(start)}: name `{word}` scoped as keyword {innermost[0]}")
        elif kind == "number":
            if not innermost[0].startswith("constant.numeric"):
                failures.append(f"{where(start)}: number {word} scoped {innermost[0] or 'nothing'}")


def option_strings(tokens, i, scopes, where, failures):
    """The strings of the option at tokens[i] (`phrase "...", "..."`), each scoped string
    whole: tokens carry their offsets (positions) for this."""
    j = i + 1
    while j < len(tokens) and tokens[j][0] == "string":
        start = tokens[j][3]
        span = scopes[start:start + len(tokens[j][1])]
        if not all(any(x.startswith("string.") for x in (s or [])) for s in span):
            failures.append(f"{where(start)}: the string of `{tokens[i][1]}` "
                            f"{tokens[j][1][:30]} is not scoped string")
        if j + 2 < len(tokens) and tokens[j + 1][1] == "," and tokens[j + 2][0] == "string":
            j += 2
        else:
            break


# The other lists of the language's words: each must hold every keyword and option word.
KEYWORD_LISTS = [
    ("compiler/lsp/src/completion.cpp", r"kKeywords\[\] = \{(.*?)\};", r'"([a-z_]+)"'),
    ("playground/page/src/language.js", r"keywords = new Set\(\((.*?)\)\.split", r"[a-z_]+"),
]


def check_keyword_lists(words, failures):
    for rel, block, word in KEYWORD_LISTS:
        found = re.search(block, (REPO / rel).read_text(), re.S)
        if found is None:
            failures.append(f"{rel}: no keyword list found: has its layout changed?")
            continue
        listed = set(re.findall(word, found.group(1)))
        for missing in sorted(words - listed):
            failures.append(f"{rel}: the keyword list lacks `{missing}`")


def main():
    package = json.loads((EXT / "package.json").read_text())
    failures = []
    for entry in package["contributes"]["grammars"] + package["contributes"]["languages"]:
        for key in ("path", "configuration"):
            if key in entry and not (EXT / entry[key]).is_file():
                failures.append(f"package.json: {entry[key]} does not exist")
    json.loads((EXT / "language-configuration.json").read_text())
    grammar = Grammar(json.loads((EXT / "syntaxes" / "culture.tmLanguage.json").read_text()))
    reserved, contextual = culture_keywords()
    options = option_words()
    keywords = (reserved, contextual, options)
    # Each reserved word alone, then every example and module, and the golden case of the
    # contextual keywords used as names.
    for word in sorted(reserved):
        scope = (grammar.tokenize(word)[0] or [""])[-1]
        if not scope.startswith(KEYWORD_SCOPES):
            failures.append(f"keyword `{word}` of Culture.g4 alone is scoped {scope or 'nothing'}")
    files = sorted((REPO / "examples").glob("*.culture")) + sorted((REPO / "stdlib").glob("**/*.culture"))
    files += sorted((REPO / "tests" / "lsp" / "data").glob("*.culture"))
    files += [REPO / "tests" / "golden" / "good" / "contextual_keywords.culture",
              REPO / "tests" / "golden" / "good" / "disclosure_phrases.culture",
              REPO / "tests" / "golden" / "good" / "lib" / "module" / "type.culture"]
    seen = set()
    for path in files:
        check_file(grammar, path, keywords, failures, seen)
    for word in sorted(contextual - seen):
        failures.append(f"contextual keyword `{word}` of Culture.g4 is never used as a keyword in "
                        f"the files checked: use it in tests/golden/good/contextual_keywords.culture")
    for word in sorted(options - seen):
        failures.append(f"feature option `{word}` is never used in the files checked: use it in "
                        f"tests/golden/good/disclosure_phrases.culture")
    check_option_lines(grammar, failures)
    check_keyword_lists(reserved | contextual | options, failures)
    for f in failures[:50]:
        print("FAIL", f)
    print(f"{grammar.count} regexes, {len(reserved)} reserved and {len(contextual)} contextual "
          f"keywords, {len(options)} option words, {len(files)} files, {len(OPTION_LINES)} lines: "
          f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
