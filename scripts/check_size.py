#!/usr/bin/env python3
"""The size limits of the C++ sources: no file over 500 lines, no function over 80.

Checks every *.h, *.cc and *.cc.in under PATHs (files or directories;
default lib and apps of the repository this script is in):

  file      its number of lines (newline characters, plus one for a last
            line without one: `wc -l`); over --max-file (500) is reported as
              PATH: N lines (limit 500)
  function  N = (line of the closing brace of its body) - (line of the
            opening brace), what clang-tidy's readability-function-size
            counts against LineThreshold ("N lines including whitespace and
            comments"): the lines after the one holding `{`, up to and
            including the one holding `}`. `void f() { return; }` on one
            line is 0, a body whose braces stand on lines 10 and 91 is 81.
            Over --max-function (80) is reported as
              PATH:LINE: function NAME is N lines (limit 80)
            LINE is the line of the function's name, NAME the name as
            written (`RunExperiment`, `ExperimentConfig::Visit`,
            `operator()`, `~Foo`, `operator bool`).

What is a function: a definition with a body, at namespace or class scope:
free functions, member functions defined in or out of their class,
constructors (initializer lists `Foo() : a_{1}, b_(2) {` included),
destructors, operators, templates, trailing return types, `const`,
`noexcept(...)`, `override`, `final`. Lambdas, local classes and their
member functions are part of the function that holds them (clang-tidy
reports a local class's member function separately too; it is not here). Not
functions: namespace and extern "C" bodies, class, struct, union and enum
bodies (their inline member functions are), brace initializers at namespace
or class scope (`const std::vector<int> kX = {1, 2};`, `Foo kBar{...};`,
`int x_{0};`, a lambda stored in a variable: `auto kF = [](int) {...};`),
declarations without a body (`= default`, `= delete`, `;`). A
function-try-block counts to the closing brace of its last handler.

How it reads C++: comments, string and character literals (raw strings
R"d(...)d" and prefixes included, and digit separators 1'000) and
preprocessor lines (with their continuations) are blanked first; of a
preprocessor conditional only the first branch is read (#else and #elif
branches are blanked), so that braces balance. Then braces are matched on
the tokens that remain. It is a heuristic scanner, not a compiler: macros
are not expanded.

Options: --max-file N, --max-function N; --stats prints, per directory
(lib/<module>/, apps/): files, lines, functions and the longest function,
then the longest function overall.

Exit status: 0 within the limits, 1 on any violation (all are listed, in
path and line order), 2 on bad usage (a PATH that does not exist).

Pure Python 3 standard library (runs with any python3).

usage: check_size.py [PATH ...] [--max-file 500] [--max-function 80] [--stats]
"""
import argparse
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SUFFIXES = (".h", ".cc", ".cc.in")


# ---------------------------------------------------------------------------
# Blanking: comments, literals and preprocessor lines become spaces (newlines
# are kept, so every offset keeps its line).


def _blank(s):
    return "".join(c if c == "\n" else " " for c in s)


IDENT_CHARS = set("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_")
RAW_PREFIXES = ("R", "u8R", "uR", "UR", "LR")


def _word_before(text, i):
    """The identifier or pp-number that ends at text[i-1] ('' if none)."""
    j = i
    while j > 0 and (text[j - 1] in IDENT_CHARS or text[j - 1] in ".'"):
        j -= 1
    return text[j:i]


def blank_code(text):
    """TEXT with comments, literal contents and preprocessor lines blanked.

    A string literal keeps its two quotes (`"   "`), a character literal
    its two apostrophes (an unterminated one is blanked whole); of a
    preprocessor conditional, the lines of every branch but the first (the
    #else branch of `#if 0`) are blanked too."""
    out = []
    i, n = 0, len(text)
    line_start = True  # only whitespace since the last newline
    cond = []  # per open #if: [a branch was taken, this branch is read]

    def directive(i):
        """The end of the preprocessor line starting at i (continuations and
        comments included) and its text without comments."""
        j = i
        words = []
        while j < n:
            c = text[j]
            if c == "\\" and j + 1 < n and text[j + 1] == "\n":
                j += 2
                continue
            if c == "\n":
                break
            if text.startswith("/*", j):
                k = text.find("*/", j + 2)
                j = n if k < 0 else k + 2
                words.append(" ")
                continue
            if text.startswith("//", j):
                while j < n and text[j] != "\n":
                    j += 2 if text[j] == "\\" and j + 1 < n and text[j + 1] == "\n" else 1
                break
            words.append(c)
            j += 1
        return j, "".join(words)

    def literal(i, quote):
        """The end of the literal opening at text[i], or None if it is not
        closed on its line."""
        j = i + 1
        while j < n and text[j] != quote and text[j] != "\n":
            j += 2 if text[j] == "\\" else 1
        return j + 1 if j < n and text[j] == quote else None

    while i < n:
        c = text[i]
        if line_start and c == "#":
            j, body = directive(i)
            m = re.match(r"#\s*(\w+)\s*(.*)", body)
            word, arg = (m.group(1), m.group(2).strip()) if m else ("", "")
            if word in ("if", "ifdef", "ifndef"):
                zero = word == "if" and arg == "0"
                cond.append([not zero, not zero])
            elif word in ("elif", "else") and cond:
                cond[-1][1] = not cond[-1][0]
                cond[-1][0] = True
            elif word == "endif" and cond:
                cond.pop()
            out.append(_blank(text[i:j]))
            i = j
            continue
        if line_start and not all(read for _, read in cond):
            j = text.find("\n", i)
            j = n if j < 0 else j
            if j > i and not text[i:j].lstrip().startswith("#"):  # a directive is read: it may end the branch
                out.append(_blank(text[i:j]))
                i = j
                continue
        if c == "\n":
            out.append(c)
            line_start = True
            i += 1
            continue
        if c in " \t\r\f\v":
            out.append(c)
            i += 1
            continue
        line_start = False
        if text.startswith("//", i):
            j = i
            while j < n and text[j] != "\n":
                j += 2 if text[j] == "\\" and j + 1 < n and text[j + 1] == "\n" else 1  # continued
            out.append(_blank(text[i:j]))
            i = j
            continue
        if text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(_blank(text[i:j]))
            i = j
            continue
        if c == '"' and _word_before(text, i) in RAW_PREFIXES:
            m = re.compile(r'"([^ ()\\\t\v\f\n]{0,16})\(').match(text, i)
            if m:
                end = text.find(")" + m.group(1) + '"', m.end())
                if end < 0:
                    out.append(_blank(text[i:]))
                    break
                j = end + len(m.group(1)) + 2
                out.append('"' + _blank(text[i + 1:j - 1]) + '"')
                i = j
                continue
        if c == "'":
            word = _word_before(text, i)
            if word[:1].isdigit() or (word[:1] == "." and word[1:2].isdigit()):
                out.append(c)  # a digit separator: 1'000'000
                i += 1
                continue
        if c in "\"'":
            j = literal(i, c)
            if j is None:  # not closed on its line: blank it to the line's end
                j = text.find("\n", i)
                j = n if j < 0 else j
                out.append(_blank(text[i:j]))
            else:
                out.append(c + _blank(text[i + 1:j - 1]) + c)
            i = j
            continue
        out.append(c)
        i += 1
    return "".join(out)


# ---------------------------------------------------------------------------
# Tokens


class Tok:
    __slots__ = ("kind", "text", "line", "end", "inner")

    def __init__(self, kind, text, line, end=None, inner=None):
        # kind: id, num, str, chr, punct; and, built by the scanner, "()"
        # (a parenthesised group, `inner` its tokens), "{}" (a skipped brace
        # initializer), "[]" (a bracketed group).
        self.kind, self.text, self.line, self.end, self.inner = kind, text, line, end, inner

    def __repr__(self):
        return "Tok(%s %r @%d)" % (self.kind, self.text, self.line)


PUNCT = ["->*", "<<=", "...", "::", "->", "==", "!=", "<=", ">=", "&&", "||", "++", "--", "+=", "-=",
         "*=", "/=", "%=", "^=", "|=", "&=", "<<", ".*"]
TOKEN = re.compile(r"""
    (?P<id>[A-Za-z_]\w*)
  | (?P<num>\.?\d(?:[eEpP][+-]|[\w.']|)*)
  | (?P<str>"[^"]*")
  | (?P<chr>'[^']*')
  | (?P<punct>%s|\S)
""" % "|".join(re.escape(p) for p in PUNCT), re.X)


def tokenize(code):
    toks = []
    line = 1
    pos = 0
    for m in TOKEN.finditer(code):
        line += code.count("\n", pos, m.start())
        pos = m.start()
        toks.append(Tok(m.lastgroup, m.group(), line))
    return toks


OPEN = {"(": ")", "[": "]", "{": "}"}


def match(toks, i):
    """Index of the token closing the bracket toks[i] (balancing all three
    kinds; an unbalanced file ends at its last token)."""
    stack = [OPEN[toks[i].text]]
    j = i + 1
    while j < len(toks):
        t = toks[j].text if toks[j].kind == "punct" else None
        if t in OPEN:
            stack.append(OPEN[t])
        elif t in (")", "]", "}"):
            # tolerate a mismatch (macros): pop to the matching kind if open
            if t in stack:
                while stack and stack.pop() != t:
                    pass
            if not stack:
                return j
        j += 1
    return len(toks) - 1


# ---------------------------------------------------------------------------
# Declarations: what a `{` at namespace or class scope opens


QUALIFIERS = {"const", "volatile", "&", "&&", "noexcept", "throw", "override", "final", "mutable",
              "constexpr", "try", "__attribute__", "[]"}
CLASS_KEYS = {"class", "struct", "union", "enum"}
ACCESS = {"public", "private", "protected"}


def _is(t, text):
    return t.kind == "punct" and t.text == text or t.kind == "id" and t.text == text


def _strip_template(h):
    """HEADER without leading `template <...>` (and `export`) heads."""
    while h and h[0].kind == "id" and h[0].text in ("template", "export"):
        if h[0].text == "export":
            h = h[1:]
            continue
        if len(h) < 2 or not _is(h[1], "<"):
            return h
        depth, j = 0, 1
        while j < len(h):
            if _is(h[j], "<"):
                depth += 1
            elif _is(h[j], ">"):
                depth -= 1
                if depth == 0:
                    break
            j += 1
        h = h[j + 1:]
    return h


def _after_qualifiers(h, k):
    """Index of the first token from k that is no declarator qualifier
    (`noexcept(...)`, `throw(...)`, `__attribute__((...))` take their group)."""
    while k < len(h):
        t = h[k]
        if t.kind in ("id", "punct", "[]") and (t.text in QUALIFIERS or t.kind == "[]"):
            k += 1
            if t.text in ("noexcept", "throw", "__attribute__") and k < len(h) and h[k].kind == "()":
                k += 1
            continue
        break
    return k


def _declarator_paren(h):
    """Index of the parameter list of a function definition whose header
    (the tokens since the last `;`, `{` or `}`, parentheses grouped) is H,
    or None when the `{` that follows H opens no function body."""
    if any(_is(t, "=") and not (i and _is(h[i - 1], "operator")) for i, t in enumerate(h)):
        return None  # an initializer (a lambda stored in a variable too)
    for i, t in enumerate(h):
        if t.kind != "()":
            continue
        k = _after_qualifiers(h, i + 1)
        if k == len(h):
            return i  # void f() const {
        if _is(h[k], "->"):
            return i  # auto f() -> T {
        if _is(h[k], ":"):
            # a constructor's initializer list: the `{` is the body after a
            # complete initializer, a brace initializer after a member name
            last = h[-1]
            if last.kind in ("()", "{}") or _is(last, "..."):
                return i
            return None
    return None


def _is_class_head(h):
    """Whether H (template heads stripped) opens a class, struct, union or
    enum body rather than, say, `struct stat st {}` (an elaborated type)."""
    keys = [i for i, t in enumerate(h) if t.kind == "id" and t.text in CLASS_KEYS]
    if not keys:
        return False
    rest = h[keys[0] + 1:]
    if rest and rest[0].kind == "id" and rest[0].text in ("class", "struct"):  # enum class
        rest = rest[1:]
    if any(_is(t, ":") for t in rest):
        return True
    # `struct stat st {...}`: a type and a variable
    return not (len(rest) == 2 and rest[0].kind == rest[1].kind == "id" and rest[1].text != "final")


def _function_name(h, p):
    """The name before the parameter list h[p], as written."""
    j = p - 1
    parts = []
    if j >= 0 and h[j].kind == "()" and not h[j].inner and j >= 1 and _is(h[j - 1], "operator"):
        parts = ["operator()"]
        j -= 2
    else:
        # operator@, operator[], operator new, operator bool, operator""_x
        k = j
        while k >= 0 and k >= p - 12 and h[k].kind != "()" and not _is(h[k], "operator"):
            k -= 1
        if k >= 0 and _is(h[k], "operator") and k < p - 1:
            sym = []
            for t in h[k + 1:p]:
                sym.append("[]" if t.kind == "[]" else t.text)
            word = any(s[:1].isalpha() or s[:1] == "_" for s in sym)
            parts = ["operator" + (" " if word and sym[0][:1].isalpha() else "") + "".join(sym)]
            j = k - 1
        elif j >= 0 and h[j].kind == "id":
            parts = [h[j].text]
            j -= 1
            if j >= 0 and _is(h[j], "~"):
                parts = ["~" + parts[0]]
                j -= 1
        else:
            return "?", h[p].line
    # qualifiers: A::B<T>::name
    while j >= 1 and _is(h[j], "::"):
        k = j - 1
        if _is(h[k], ">"):
            depth = 0
            while k >= 0:
                if _is(h[k], ">"):
                    depth += 1
                elif _is(h[k], "<"):
                    depth -= 1
                    if depth == 0:
                        break
                k -= 1
            k -= 1
        if k < 0 or h[k].kind != "id":
            break
        parts.insert(0, "".join(t.text if t.kind != "()" else "(...)" for t in h[k:j]) + "::")
        j = k - 1
    first = j + 1
    return "".join(parts), h[first].line if first < p else h[p].line


class Function:
    __slots__ = ("name", "line", "open_line", "close_line")

    def __init__(self, name, line, open_line, close_line):
        self.name, self.line, self.open_line, self.close_line = name, line, open_line, close_line

    @property
    def length(self):
        return self.close_line - self.open_line


def _group(toks, i, kind):
    """The bracketed group toks[i] (one token), and the index after it."""
    j = match(toks, i)
    inner = toks[i + 1:j]
    return Tok(kind, toks[i].text + toks[j].text, toks[i].line, toks[j].line, inner), j + 1


def scan(toks, i, functions, top):
    """Reads the declarations of one scope from toks[i] up to its closing
    brace; appends the functions defined in it. Returns the index after
    the closing brace (or the end)."""
    h = []
    while i < len(toks):
        t = toks[i]
        if t.kind == "punct" and t.text == "}":
            if top:  # unbalanced: ignore
                i += 1
                h = []
                continue
            return i + 1
        if t.kind == "punct" and t.text == ";":
            h = []
            i += 1
            continue
        if t.kind == "punct" and t.text == ":" and len(h) == 1 and h[0].kind == "id" and h[0].text in ACCESS:
            h = []
            i += 1
            continue
        if t.kind == "punct" and t.text in "([":
            g, i = _group(toks, i, "()" if t.text == "(" else "[]")
            h.append(g)
            continue
        if t.kind == "punct" and t.text == "{":
            body = _strip_template(h)
            p = _declarator_paren(body)
            if p is not None:
                name, line = _function_name(body, p)
                j = match(toks, i)
                # a function-try-block: its handlers belong to it
                while j + 3 < len(toks) and _is(toks[j + 1], "catch") and _is(toks[j + 2], "("):
                    k = match(toks, j + 2)
                    if k + 1 < len(toks) and _is(toks[k + 1], "{"):
                        j = match(toks, k + 1)
                    else:
                        break
                functions.append(Function(name, line, t.line, toks[j].line))
                h = []
                i = j + 1
                continue
            first = body[0].text if body else ""
            if first == "inline" and len(body) > 1:
                first = body[1].text
            if first == "namespace" or (first == "extern" and len(body) == 2 and body[1].kind == "str"):
                i = scan(toks, i + 1, functions, False)
                h = []
                continue
            if _is_class_head(body) and not any(_is(x, "=") for x in body):
                if any(_is(x, "enum") for x in body):
                    i = match(toks, i) + 1  # enumerators: no functions
                else:
                    i = scan(toks, i + 1, functions, False)
                h = []
                continue
            g, i = _group(toks, i, "{}")  # a brace initializer: the declaration goes on
            h.append(g)
            continue
        h.append(t)
        i += 1
    return i


def count_lines(text):
    return text.count("\n") + (1 if text and not text.endswith("\n") else 0)


def functions_of(text):
    """The functions defined in the C++ source TEXT, in order."""
    functions = []
    scan(tokenize(blank_code(text)), 0, functions, True)
    return functions


# ---------------------------------------------------------------------------
# The check


def display(path):
    """PATH relative to the repository when it is inside it."""
    a = os.path.abspath(path)
    try:
        rel = os.path.relpath(a, ROOT)
    except ValueError:
        return path
    return rel if not rel.startswith("..") else path


def sources(paths):
    out = []
    for p in paths:
        if os.path.isfile(p):
            out.append(p)
            continue
        for d, subdirs, files in os.walk(p):
            subdirs.sort()
            out += [os.path.join(d, f) for f in sorted(files) if f.endswith(SUFFIXES)]
    return sorted(set(out), key=display)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("paths", nargs="*", metavar="PATH",
                    help="files or directories (default: lib and apps of the repository)")
    ap.add_argument("--max-file", type=int, default=500, metavar="N", help="lines per file (default 500)")
    ap.add_argument("--max-function", type=int, default=80, metavar="N",
                    help="lines per function body, as clang-tidy counts them (default 80)")
    ap.add_argument("--stats", action="store_true", help="print per-directory sizes and the longest functions")
    args = ap.parse_args(argv)
    paths = args.paths or [os.path.join(ROOT, "lib"), os.path.join(ROOT, "apps")]
    missing = [p for p in paths if not os.path.exists(p)]
    if missing:
        print("check_size.py: %s: no such file or directory" % missing[0], file=sys.stderr)
        return 2
    violations = []
    stats = {}  # directory -> [files, lines, functions, longest Function and its path]
    n_files = n_functions = 0
    for path in sources(paths):
        with open(path, encoding="utf-8", errors="replace") as f:
            text = f.read()
        shown = display(path)
        lines = count_lines(text)
        functions = functions_of(text)
        n_files += 1
        n_functions += len(functions)
        if lines > args.max_file:
            violations.append("%s: %d lines (limit %d)" % (shown, lines, args.max_file))
        for fn in functions:
            if fn.length > args.max_function:
                violations.append("%s:%d: function %s is %d lines (limit %d)"
                                  % (shown, fn.line, fn.name, fn.length, args.max_function))
        s = stats.setdefault(os.path.dirname(shown) or ".", [0, 0, 0, None])
        s[0] += 1
        s[1] += lines
        s[2] += len(functions)
        for fn in functions:
            if s[3] is None or fn.length > s[3][0].length:
                s[3] = (fn, shown)
    if args.stats:
        rows = [("directory", "files", "lines", "functions", "longest function")]
        best = None
        for d in sorted(stats):
            files, lines, nfun, longest = stats[d]
            text = "-"
            if longest:
                fn, shown = longest
                text = "%s (%s:%d) %d lines" % (fn.name, os.path.basename(shown), fn.line, fn.length)
                if best is None or fn.length > best[0].length:
                    best = longest
            rows.append((d + "/", str(files), str(lines), str(nfun), text))
        widths = [max(len(r[k]) for r in rows) for k in range(4)]
        for r in rows:
            print("%-*s  %*s  %*s  %*s  %s" % (widths[0], r[0], widths[1], r[1], widths[2], r[2],
                                              widths[3], r[3], r[4]))
        if best:
            print("longest function: %s:%d: %s, %d lines" % (best[1], best[0].line, best[0].name, best[0].length))
    for v in violations:
        print(v)
    if violations:
        print("check_size.py: %d violation%s (limits: %d lines per file, %d per function)"
              % (len(violations), "" if len(violations) == 1 else "s", args.max_file, args.max_function))
        return 1
    print("check_size.py: %d files, %d functions within the limits (%d lines per file, %d per function)"
          % (n_files, n_functions, args.max_file, args.max_function))
    return 0


if __name__ == "__main__":
    sys.exit(main())
