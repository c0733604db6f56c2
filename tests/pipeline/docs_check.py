#!/usr/bin/env python3
"""Checks that the documentation names only what exists: one line `FILE:LINE: what` per dead
reference, exit status 1 if there is one (2 if the sources it reads have changed shape).

Documents: README.md, docs/**/*.md and bench/README.md. What exists is read from the sources,
never from a build, so the check runs on a fresh clone in a second. It checks:

  paths     a path in the text whose first component is a top-level directory of the repository
            (libs/dem/src/deposit.cpp, schemas/*.sql, docs/studies/lammps-taps/) and the target
            of a Markdown link (relative to its page), with its #anchor, against the files git
            tracks or would track (not the ignored ones). `*`, `<name>` and `{a,b}` are patterns;
            a path is cut at `…`. Paths under OUTPUTS (build/, results/, ...) are outputs.
  sections  `page.md`, "Heading" and `page.md` §8: a heading of that page.
  make      the targets of `make [FLAGS] -C pipeline [NAME=VALUE...] TARGET...`: the rules of
            pipeline/Makefile and of the .mk files it includes, and the --eval rules of the line.
  cmake     `cmake --build DIR --target T...`: the names of add_executable, add_library,
            add_custom_target and the gn_add_* helpers in CMakeLists.txt and cmake/*.cmake, and
            the targets CMake itself defines (CMAKE_TARGETS).
  options   `--name` and `-x` after tapsim, compress, tapsim-relax-check or `netan SUBCOMMAND`
            (also as a path: build/apps/netan/netan): the add_options() chains and the
            visit_run_params lists of the tools' sources (TOOL_SOURCES); `netan WORD` must be a
            subcommand of apps/netan/commands.hpp.
  sql       TABLE.COLUMN in the text, and in SQL (```sql blocks, and quoted strings holding a
            SELECT in other code blocks) ALIAS.COLUMN of the FROM/JOIN tables and the bare
            columns of every SELECT whose FROM names only tables of ours. The tables are those of
            schemas/0*.sql and schemas/views.sql, applied in order to an in-memory SQLite, and the
            wide views libs/store/src/state_statistics.cpp creates from them.
  history   wording about how the project was made rather than what it is (HISTORY).

Limits. In prose (outside `code`) only the word after `make -C pipeline` and the option right
after a tool (or after `netan SUBCOMMAND`) are checked, and a word after netan is not taken for a
subcommand. A path whose first component is not a top-level directory (a bare file name,
`data/sweep.key` of a results directory, a misspelt first directory) is not checked. SQL: no
columns of a FROM subquery, a CTE or a table the text makes itself (`.import`, netan summary's
CSV); select-list aliases are known only when written with AS; quoted identifiers are skipped.
What prose claims about a number, a stream or a range ("migrations 001 to 009", "printed on
stderr") is not checked: only names are.

Usage: docs_check.py [-v] [--root DIR]   (-v: the count of dead references of each document)
"""
import argparse
import fnmatch
import functools
import os
import re
import sqlite3
import subprocess
import sys
from dataclasses import dataclass, field

DOCUMENTS = ("README.md", "docs/*.md", "bench/README.md")  # fnmatch: * spans /
# Paths that are outputs, not repository files: build directories, the presets' results, and
# docs/results/, where make -C pipeline PRESET=paper results-page PAGE=... writes the page that
# is then committed.
OUTPUTS = re.compile(r"(build|build-[\w-]+|results|docs/results)(/|$)")
# Wording about the project's development rather than the project.
HISTORY = re.compile(r"\bissues?\b|\bsession|budget|this branch|branch point|another engineer|"
                     r"other engineers|preset owner", re.IGNORECASE)
# Targets every CMake build directory has (Ninja and Makefile generators, with CTest).
CMAKE_TARGETS = frozenset(
    {"all", "clean", "help", "install", "test", "edit_cache", "rebuild_cache"})
# Where each tool's options are declared: the shared options, the tool's own, its run parameters.
TOOL_SOURCES = {
    "tapsim": ("apps/common/src/command_line.cpp", "apps/tapsim/main.cpp",
               "apps/tapsim/tapsim_config.hpp"),
    "compress": ("apps/common/src/command_line.cpp", "apps/compress/main.cpp",
                 "apps/compress/compress_config.hpp"),
    "tapsim-relax-check": ("apps/tapsim/relax_check.cpp",),
}
NETAN_OPTIONS = "apps/netan/command_options.cpp"
NETAN_COMMANDS = "apps/netan/commands.hpp"
NETAN_MAIN = "apps/netan/main.cpp"
STATE_VIEWS = "libs/store/src/state_statistics.cpp"
# Words after a dot that make TABLE.WORD a file name, not a column.
FILE_SUFFIXES = frozenset(
    "csv sql db json svg png md txt stamp run html py cpp hpp sh mk gp log key bed".split())


class SourceError(Exception):
    """A source the check reads no longer has the shape it expects (the check needs updating)."""


@dataclass(frozen=True, order=True)
class Problem:
    path: str
    line: int
    message: str

    def __str__(self):
        return f"{self.path}:{self.line}: {self.message}"


# ---- what exists -------------------------------------------------------------------------------

def read(root, rel):
    try:
        with open(os.path.join(root, rel), encoding="utf-8") as f:
            return f.read()
    except OSError as e:
        raise SourceError(f"{rel}: {e.strerror}") from None


def repository_files(root):
    """The files git tracks or would track (untracked, not ignored); every file if no git."""
    try:
        out = subprocess.run(["git", "-C", root, "ls-files", "--cached", "--others",
                              "--exclude-standard", "-z"], capture_output=True, check=True)
        return {p for p in out.stdout.decode().split("\0") if p}
    except (OSError, subprocess.CalledProcessError):
        found = set()
        for top, dirs, files in os.walk(root):
            dirs[:] = [d for d in dirs if d != ".git" and
                       not OUTPUTS.match(os.path.relpath(os.path.join(top, d), root))]
            found.update(os.path.relpath(os.path.join(top, f), root) for f in files)
        return found


def make_targets(root):
    """Rule targets of pipeline/Makefile and the files it includes (names, not file rules)."""
    rule = re.compile(r"^([^\s#=:.][^=:#\n]*?)[ \t]*&?::?(?!=)", re.M)  # not .PHONY: rules
    include = re.compile(r"^-?s?include\s+(.+)$", re.M)
    targets, pending, seen = set(), ["pipeline/Makefile"], set()
    while pending:
        rel = pending.pop()
        if rel in seen:
            continue
        seen.add(rel)
        text = read(root, rel)
        for m in include.finditer(text):
            for word in m.group(1).split():
                pending.append("pipeline/" + word.replace("$(CURDIR)/", ""))
        for m in rule.finditer(text):
            if "$" not in m.group(1):  # targets made by functions or variables are files
                targets.update(m.group(1).split())
    return targets


def cmake_targets(root, files):
    """Targets that CMakeLists.txt and cmake/*.cmake build, loops over names expanded (not
    INTERFACE libraries or ALIASes: nothing to build)."""
    command = re.compile(r"\b(add_executable|add_library|add_custom_target|gn_add_executable|"
                         r"gn_add_library|gn_add_test)\(\s*([^\s)]+)(?=[\s)])"
                         r"(?!\s+(?:INTERFACE|ALIAS)\b)")
    loop = re.compile(r"\bforeach\((\w+)((?:\s+[\w.-]+)+)\)(.*?)\bendforeach", re.S)
    names = set(CMAKE_TARGETS)
    for rel in sorted(files):
        if not (os.path.basename(rel) == "CMakeLists.txt" or re.match(r"cmake/.*\.cmake$", rel)):
            continue
        text = re.sub(r"#[^\n]*", "", read(root, rel))
        found = command.findall(text)
        for var, items, body in loop.findall(text):
            found += [(kind, name.replace("${%s}" % var, item))
                      for kind, name in command.findall(body) for item in items.split()]
        names.update("gn_" + name if kind == "gn_add_library" else name for kind, name in found)
    return {n for n in names if "$" not in n}


def statement_end(text, start):
    """Index of the `;` that ends the C++ statement at `start` (strings and parentheses skipped)."""
    depth, k = 0, start
    while k < len(text):
        c = text[k]
        if c == '"':
            k += 1
            while text[k] != '"':
                k += 2 if text[k] == "\\" else 1
        elif c in "([{":
            depth += 1
        elif c in ")]}":
            depth -= 1
        elif c == ";" and depth <= 0:
            return k
        k += 1
    return k


def declared_options(code):
    """Options of C++ code: names in add_options() chains and in visitor calls v("name", ...),
    as {"--name", "-x"} (a name "help,h" gives --help and -h)."""
    options = set()
    for m in re.finditer(r"add_options\(\)", code):
        chain = code[m.start():statement_end(code, m.start())]
        for long, short in re.findall(r'\)\s*\(\s*"([a-z][\w-]*)(?:,(\w))?"', chain):
            options.add("--" + long)
            if short:
                options.add("-" + short)
    options.update("--" + name for name in re.findall(r'\bv\(\s*"([a-z][\w-]*)"', code))
    return options


def tool_options(root):
    """{tool: options} for tapsim, compress and tapsim-relax-check."""
    out = {}
    for tool, sources in TOOL_SOURCES.items():
        out[tool] = set().union(*(declared_options(read(root, rel)) for rel in sources))
        if "--help" not in out[tool] or len(out[tool]) < 2:
            raise SourceError(f"{', '.join(sources)}: no options found for {tool}")
    return out


def netan_commands(root):
    """{subcommand: options}; the key "" holds netan's own (--help, --version, --identity)."""
    names = re.findall(r'\{"([a-z]+)",', read(root, NETAN_COMMANDS))
    code, header = read(root, NETAN_OPTIONS), read(root, NETAN_OPTIONS.replace(".cpp", ".hpp"))
    starts = [m for m in re.finditer(r"options_description (\w+)::options\(", code)]
    own, caption, calls = {}, {}, {}
    for k, m in enumerate(starts):
        body = code[m.start():starts[k + 1].start() if k + 1 < len(starts) else len(code)]
        struct = m.group(1)
        own[struct] = declared_options(body)
        named = re.search(r'"netan (\w+) options"', body)
        if named:
            caption[named.group(1)] = struct
        calls[struct] = []
        for member in re.findall(r"\b(\w+)\.options\(", body):
            typed = re.search(r"^\s*(\w+)\s+%s\s*;" % member, header, re.M)
            if not typed:
                raise SourceError(f"{NETAN_OPTIONS}: no type for the member {member}")
            calls[struct].append(typed.group(1))
    commands = {}
    for name in names:
        if name not in caption:
            raise SourceError(f"{NETAN_OPTIONS}: no \"netan {name} options\" for a subcommand "
                              f"of {NETAN_COMMANDS}")
        struct = caption[name]
        commands[name] = own[struct].union(*(own[c] for c in calls[struct]))
    commands[""] = set(re.findall(r'name == "(-[-\w]+)"', read(root, NETAN_MAIN)))
    if not names or not commands[""]:
        raise SourceError(f"{NETAN_COMMANDS}, {NETAN_MAIN}: no subcommands or options found")
    return commands


def c_literals(code):
    """The string literals of C++ code, adjacent ones joined, escapes resolved."""
    out = []
    for m in re.finditer(r'"(?:[^"\\]|\\.)*"(?:\s*"(?:[^"\\]|\\.)*")*', code):
        parts = re.findall(r'"((?:[^"\\]|\\.)*)"', m.group(0))
        out.append(re.sub(r"\\(.)", lambda e: "\n" if e.group(1) == "n" else e.group(1),
                          "".join(parts)))
    return out


def schema_columns(root, files):
    """{table or view: columns} of a database built from schemas/ as gn::store builds it: the
    migrations in order, views.sql, then the wide views of state_statistics.cpp."""
    db = sqlite3.connect(":memory:")
    for rel in sorted(p for p in files if re.match(r"schemas/\d+_\w+\.sql$", p)) + [
            "schemas/views.sql"]:
        try:
            db.executescript(read(root, rel))
        except sqlite3.Error as e:
            raise SourceError(f"{rel}: {e}") from None
    code = read(root, STATE_VIEWS)
    body = code[code.find("void create_state_views("):code.find("void refresh_state_statistics(")]
    wide = re.search(r"kWideColumns\[\] = \{(.*?)\};", code, re.S)
    literals = c_literals(body)
    query = [s for s in literals if s.startswith("SELECT quantity FROM quantities")]
    template = [s for s in literals if "{0}_{2}" in s]
    views = [s for s in literals if s.startswith("CREATE VIEW")]
    if not (wide and query and template and views):
        raise SourceError(f"{STATE_VIEWS}: create_state_views() no longer has the shape "
                          "docs_check.py reads (kWideColumns, the column template, CREATE VIEW)")
    pairs = re.findall(r'\{"(\w+)",\s*"(\w+)"\}', wide.group(1))
    columns = "".join(template[0].format(name, column, suffix)
                      for (name,) in db.execute(query[0]) for column, suffix in pairs)
    try:
        for sql in views:
            db.execute(sql.format(columns) if "{}" in sql else sql)
        tables = [name for (name,) in db.execute(
            "SELECT name FROM sqlite_schema WHERE type IN ('table', 'view')")]
        return {t: {row[1] for row in db.execute(f"PRAGMA table_info({t})")} for t in tables}
    except sqlite3.Error as e:  # a view names what the schema no longer has
        raise SourceError(f"schemas/ and {STATE_VIEWS}: {e}") from None


FENCE = re.compile(r"\s*(```+|~~~+)\s*([\w+-]*)")


def markdown_parts(text):
    """A Markdown text as ("line", number, line) outside code blocks and ("fence", number of its
    first line, language, lines) for each fenced block, in order."""
    lines, k = text.splitlines(), 0
    while k < len(lines):
        fence = FENCE.match(lines[k])
        if not fence:
            yield "line", k + 1, lines[k]
            k += 1
            continue
        end = k + 1
        while end < len(lines) and not lines[end].lstrip().startswith(fence.group(1)):
            end += 1
        yield "fence", k + 2, fence.group(2).lower(), lines[k + 1:end]
        k = end + 1


def outside_fences(text):
    """The text with every line of a fenced block emptied (line numbers kept)."""
    out = []
    for part in markdown_parts(text):
        out += [part[2]] if part[0] == "line" else [""] * (len(part[3]) + 2)
    return "\n".join(out)


def headings(text):
    """The headings of a Markdown text, outside code blocks."""
    return [p[2].lstrip("#").strip() for p in markdown_parts(text)
            if p[0] == "line" and re.match(r"#{1,6}\s", p[2])]


@dataclass
class Repository:
    """What the documentation may name, read from the sources under `root`."""
    root: str
    files: set
    dirs: set
    make: set
    cmake: set
    tools: dict
    netan: dict
    tables: dict
    _headings: dict = field(default_factory=dict)

    @classmethod
    def load(cls, root):
        files = repository_files(root)
        dirs = {os.path.dirname(p) for p in files}
        dirs |= {d for p in list(dirs) for d in parent_dirs(p)}
        dirs.discard("")
        return cls(root, files, dirs, make_targets(root), cmake_targets(root, files),
                   tool_options(root), netan_commands(root), schema_columns(root, files))

    @functools.cached_property
    def path_pattern(self):
        """A path whose first component is a top-level directory or an output directory."""
        roots = "|".join(re.escape(d) for d in sorted({d.split("/")[0] for d in self.dirs}))
        return re.compile(
            rf"(?<![\w.$/~<{{-])(?:{roots}|build|build-[\w-]+|results)/(?:{PATH_CHARS})?")

    def headings(self, rel):
        if rel not in self._headings:
            self._headings[rel] = headings(read(self.root, rel))
        return self._headings[rel]


def parent_dirs(path):
    parts = path.split("/")
    return ["/".join(parts[:k]) for k in range(1, len(parts))]


# ---- the documents -----------------------------------------------------------------------------

@dataclass(frozen=True)
class Span:
    """A piece of a document: prose, code (an inline `span` or a line of a code block; a shell
    comment is prose) or sql."""
    line: int
    text: str
    kind: str


SQL_STRING = re.compile(r"""(["'])((?:(?!\1).)*?\bSELECT\b(?:(?!\1).)*)\1""", re.S | re.I)


def shell_comment(line):
    """Index of the # that starts a shell comment in `line` (outside quotes), or len(line)."""
    quote = None
    for k, c in enumerate(line):
        if quote:
            quote = None if c == quote else quote
        elif c in "\"'":
            quote = c
        elif c == "#" and (k == 0 or line[k - 1].isspace()):
            return k
    return len(line)


def block_spans(lines, first, lang):
    """Spans of a fenced block whose first line is line number `first`."""
    text = "\n".join(lines)
    if lang == "sql":
        return [Span(first, text, "sql")]
    out = [Span(first + text.count("\n", 0, m.start()), m.group(2), "sql")
           for m in SQL_STRING.finditer(text)]
    blanked = SQL_STRING.sub(lambda m: re.sub(r"[^\n]", " ", m.group(0)), text).split("\n")
    k = 0
    while k < len(blanked):
        start, logical = k, blanked[k]
        while logical.endswith("\\") and k + 1 < len(blanked):
            k += 1
            logical = logical[:-1] + " " + blanked[k]
        cut = shell_comment(logical) if lang in ("sh", "bash", "console", "") else len(logical)
        out.append(Span(first + start, logical[:cut], "code"))
        if cut < len(logical):
            out.append(Span(first + start, logical[cut + 1:], "prose"))
        k += 1
    return out


def spans(text):
    """The spans of a Markdown text, in order."""
    out = []
    for part in markdown_parts(text):
        if part[0] == "fence":
            out += block_spans(part[3], part[1], part[2])
            continue
        _, number, line = part
        for m in re.finditer(r"`([^`]+)`", line):
            kind = "sql" if re.match(r"\s*(SELECT|WITH)\b", m.group(1), re.I) else "code"
            out.append(Span(number, m.group(1), kind))
        out.append(Span(number, re.sub(r"`[^`]+`", " ", line), "prose"))
    return out


# ---- commands ----------------------------------------------------------------------------------

WORD = re.compile(r"""[A-Za-z_]\w*=(?:"[^"]*"|'[^']*'|[^\s"'])*|"[^"]*"|'[^']*'|\S+""")
TOOL = re.compile(r"(?<![^\s(|;&=`\[])(?:[\w.${}/-]*/)?(tapsim-relax-check|tapsim|compress|netan)"
                  r"(?=\s|$)")
MAKE = re.compile(r"(?<![\w-])make\s+(?:-[^C\s]\S*\s+)*-C\s+pipeline/?(?=\s|$)")
CMAKE = re.compile(r"(?<![\w-])cmake\s+--build\s+\S+")


def command_words(text):
    """The words of a command up to its end (a pipe, ;, &&, a redirection, a closing `)`);
    a | inside [...] separates alternatives, not commands."""
    words, depth = [], 0
    for word in WORD.findall(text):
        if depth == 0 and (word in ("|", "||", "&&", ";", "&") or word[0] in "<>" or
                           re.match(r"\d>", word)):
            break
        depth += word.count("[") - word.count("]")
        ends = word.endswith((";", ")")) and not word.startswith(("'", '"'))
        words.append(word.strip("[]);") if not word.startswith(("'", '"')) else word)
        if ends and depth <= 0:
            break
    return words


def option_of(word):
    """The option a word names ("--name", "-x"), or None."""
    m = re.match(r"(--[a-z][\w-]*)(=.*)?$|(-[A-Za-z])$", word)
    return (m.group(1) or m.group(3)) if m else None


def check_tool(words, tool, repo, prose):
    """Problems of the words after a tool name."""
    if tool == "netan":
        sub = words[0] if words and re.fullmatch(r"[a-z]+", words[0]) else None
        if sub and sub not in repo.netan:
            return [] if prose else [f"netan {sub}: no such subcommand ({NETAN_COMMANDS})"]
        known, label = repo.netan[sub or ""], f"netan {sub}" if sub else "netan"
        words = words[1:] if sub else words
    else:
        known, label = repo.tools[tool], tool
    if prose:
        words = words[:1]
    return [f"{label} {o}: no such option" for o in map(option_of, words) if o and o not in known]


def check_make(words, repo, prose):
    """Problems of the words after `make -C pipeline`: its targets up to the end of the command
    (in prose the first), the rules of its --eval included."""
    targets, defined, eval_text = [], set(), False
    for word in words:
        if eval_text:
            defined.update(re.findall(r"([\w.-]+)\s*:", word.strip("'\"")))
            eval_text = False
        elif word == "--eval":
            eval_text = True
        elif word in ("…", "...") or not re.fullmatch(r"[\w.+-]+|[A-Za-z_]\w*=.*", word):
            break  # elided, or not a make word: the command has ended (prose, program output)
        elif not (word.startswith("-") or "=" in word or word.isdigit() or word.isupper()):
            targets.append(word)
            if prose:
                break
    rules = repo.make | defined
    return [f"make -C pipeline {t}: no such target in pipeline/Makefile or the files it "
            "includes" for t in targets
            if not any(fnmatch.fnmatchcase(t, r.replace("%", "*")) for r in rules)]


def check_cmake(words, repo):
    targets, collecting = [], False
    for word in words:
        if word.startswith("-"):
            collecting = word == "--target"
        elif collecting:
            targets.append(word)
    return [f"cmake --build --target {t}: no such target in the CMake files" for t in targets
            if t not in repo.cmake]


def command_problems(span, repo):
    prose = span.kind == "prose"
    out = []
    for m in TOOL.finditer(span.text):
        out += check_tool(command_words(span.text[m.end():]), m.group(1), repo, prose)
    for m in MAKE.finditer(span.text):
        out += check_make(command_words(span.text[m.end():]), repo, prose)
    for m in CMAKE.finditer(span.text):
        out += check_cmake(command_words(span.text[m.end():]), repo)
    return out


# ---- SQL ---------------------------------------------------------------------------------------

SQL_WORDS = frozenset("""select from where and or not null is in as on using join left right
inner outer cross natural group by order having limit offset union all except intersect distinct
case when then else end between like glob escape exists cast asc desc with recursive values over
partition window rows range preceding following current row filter collate true false integer
real text blob numeric nulls first last""".split())
CLAUSE_END = frozenset("where group order limit having window".split())


def sql_tokens(sql):
    sql = re.sub(r"--[^\n]*", " ", sql)
    sql = re.sub(r"'(?:[^']|'')*'", "''", sql)
    return re.findall(r"[A-Za-z_]\w*|\d+(?:\.\d*)?|''|\S", sql)


def split_subqueries(tokens):
    """The tokens with each parenthesised SELECT replaced by "(?)", and those subqueries."""
    out, subs, k = [], [], 0
    while k < len(tokens):
        if tokens[k] == "(" and k + 1 < len(tokens) and tokens[k + 1].lower() in ("select",
                                                                                  "with"):
            depth, end = 0, k
            while end < len(tokens):
                depth += {"(": 1, ")": -1}.get(tokens[end], 0)
                if depth == 0:
                    break
                end += 1
            subs.append(tokens[k + 1:end])
            out.append("(?)")
            k = end + 1
        else:
            out.append(tokens[k])
            k += 1
    return out, subs


def from_tables(clause):
    """{alias: table} of a FROM clause (a table is also its own alias); None for an item that
    is not a plain table (a subquery, a table-valued function)."""
    aliases, k, expect = {}, 0, True
    while k < len(clause):
        word = clause[k]
        low = word.lower()
        if expect:
            if word == "(?)" or (k + 1 < len(clause) and clause[k + 1] == "("):
                aliases[word] = None
            else:
                aliases[word] = word
                nxt = clause[k + 1:k + 3]
                if nxt and nxt[0].lower() == "as":
                    nxt = nxt[1:]
                if (nxt and re.fullmatch(r"[A-Za-z_]\w*", nxt[0]) and
                        nxt[0].lower() not in SQL_WORDS):
                    aliases[nxt[0]] = word
            expect = False
        if word == "," or low == "join":
            expect = True
        k += 1
    return aliases


def check_select(tokens, tables, outer):
    """Problems of one SELECT (subqueries already split off); `outer`: the columns a correlated
    subquery may name from the query around it."""
    low = [t.lower() for t in tokens]
    if "select" not in low or "from" not in low:
        return [], set()
    start, frm = low.index("select"), low.index("from")
    end = next((k for k in range(frm + 1, len(low)) if low[k] in CLAUSE_END), len(low))
    aliases = from_tables(tokens[frm + 1:end])
    problems = []
    for k in range(len(tokens) - 2):
        alias, dot, column = tokens[k:k + 3]
        if dot == "." and aliases.get(alias) in tables and column != "*":
            if column not in tables[aliases[alias]]:
                problems.append(f"{aliases[alias]}.{column}: no such column")
    ours = [t for t in aliases.values() if t is not None]
    if None in aliases.values() or not ours or any(t not in tables for t in ours):
        return problems, set()
    columns = set().union(*(tables[t] for t in ours))
    named = {tokens[k + 1] for k in range(len(tokens) - 1) if low[k] == "as"}
    for k in list(range(start + 1, frm)) + list(range(end, len(tokens))):
        word = tokens[k]
        if (not re.fullmatch(r"[A-Za-z_]\w*", word) or low[k] in SQL_WORDS or
                word in named | columns | outer or
                (k + 1 < len(tokens) and tokens[k + 1] in ("(", ".")) or
                (k and tokens[k - 1] == ".") or (k and low[k - 1] == "as")):
            continue
        problems.append(f"{word}: no such column in {', '.join(sorted(set(ours)))}")
    return problems, columns


def sql_problems(sql, tables, outer=frozenset()):
    """Problems of the SQL text (every statement, compound part and subquery)."""
    tokens, subs = split_subqueries(sql_tokens(sql))
    problems, columns = [], set()
    part = []
    for token in tokens + [";"]:
        if token == ";" or token.lower() in ("union", "except", "intersect"):
            found, cols = check_select(part, tables, outer)
            problems += found
            columns |= cols
            part = []
        else:
            part.append(token)
    for sub in subs:
        problems += sql_problems(" ".join(sub), tables, outer | columns)
    return problems


def column_problems(text, tables):
    """TABLE.COLUMN in non-SQL text."""
    out = []
    for table, column in re.findall(r"(?<![\w./-])([a-z_]+)\.([a-z_]\w*)\b", text):
        if table in tables and column not in FILE_SUFFIXES and column not in tables[table]:
            out.append(f"{table}.{column}: no such column")
    return out


# ---- paths, links, sections --------------------------------------------------------------------

PATH_CHARS = r"(?:\{[^}\s]*\}|[\w.*<>…+\-/])+"


def expand_braces(path):
    m = re.search(r"\{([^{}]*)\}", path)
    if not m:
        return [path]
    return [p for alt in m.group(1).split(",")
            for p in expand_braces(path[:m.start()] + alt + path[m.end():])]


def path_exists(path, repo):
    """Whether a repository path (pattern or not) names a file or directory of the repository."""
    for alt in expand_braces(path):
        alt = alt.split("…")[0].split("...")[0]
        if "…" in path or "..." in path:
            alt = alt.rsplit("/", 1)[0]
        alt = alt.rstrip("/")
        if not alt:
            continue
        if re.search(r"[*<]", alt):
            pattern = re.sub(r"<[^>]*>", "*", alt)
            if not any(fnmatch.fnmatchcase(p, pattern) for p in repo.files | repo.dirs):
                return False
        elif alt not in repo.files and alt not in repo.dirs:
            return False
    return True


def path_problems(text, repo):
    out = []
    for m in repo.path_pattern.finditer(text):
        path = m.group(0).rstrip(".,:;-")
        if OUTPUTS.match(path) or text[:m.start()].endswith("]("):
            continue  # an output, or a link's target (relative to its page: link_problems)
        if not path_exists(path, repo):
            out.append(f"{path}: no such file or directory in the repository")
    return out


def slug(heading):
    """GitHub's anchor of a heading."""
    text = re.sub(r"[`*_]", "", heading).strip().lower()
    return re.sub(r"[^\w\- ]", "", text).replace(" ", "-")


def normal(text):
    return re.sub(r"\s+", " ", re.sub(r"[`*]", "", text)).strip().lower()


def resolve(page, doc, repo):
    """The repository file a page name means: from the root, from the document's directory, or
    the one Markdown file of that name."""
    here = os.path.normpath(os.path.join(os.path.dirname(doc), page))
    for candidate in (page, here):
        if candidate in repo.files:
            return candidate
    named = [p for p in repo.files if os.path.basename(p) == os.path.basename(page)]
    return named[0] if len(named) == 1 else None


def link_problems(text, doc, repo):
    out = []
    for target in re.findall(r"\]\(([^)\s]+)\)", text):
        if re.match(r"[a-z]+:", target):
            continue
        path, _, anchor = target.partition("#")
        rel = os.path.normpath(os.path.join(os.path.dirname(doc), path)) if path else doc
        if rel not in repo.files and rel not in repo.dirs:
            out.append(f"link ({target}): no such file or directory")
        elif anchor and rel.endswith(".md") and anchor not in map(slug, repo.headings(rel)):
            out.append(f"link ({target}): no heading #{anchor} in {rel}")
    return out


SECTION = re.compile(r"`?((?:[\w.-]+/)*[\w.-]+\.md)`?(?:,\s*|\s+)(?:\"([^\"]+)\"|§\s*(\d+\w*))")


def section_problems(text, doc, repo):
    """`page.md`, "Heading" and `page.md` §N in one prose text; (offset, message)."""
    out = []
    for m in SECTION.finditer(text):
        page = resolve(m.group(1), doc, repo)
        if page is None:
            continue
        heads = [normal(h) for h in repo.headings(page)]
        if m.group(2):
            want = normal(m.group(2))
            ok = any(h.startswith(want) or want in h for h in heads)
            what = f'"{m.group(2)}"'
        else:
            ok = any(re.match(rf"{re.escape(m.group(3))}[.\s]", h) for h in heads)
            what = f"§{m.group(3)}"
        if not ok:
            out.append((m.start(), f"{m.group(1)} {what}: no such heading in {page}"))
    return out


# ---- one document ------------------------------------------------------------------------------

def check_document(doc, text, repo):
    """Every dead reference of the Markdown `text` of repository file `doc`, as Problems."""
    found = []
    pieces = spans(text)
    for span in pieces:
        messages = []
        if span.kind == "sql":
            messages += sql_problems(span.text, repo.tables)
        else:
            messages += command_problems(span, repo)
            messages += column_problems(span.text, repo.tables)
        if span.kind == "prose":
            messages += link_problems(span.text, doc, repo)
        found += [Problem(doc, span.line, msg) for msg in messages]
    for number, line in enumerate(text.splitlines(), 1):
        found += [Problem(doc, number, msg) for msg in path_problems(line, repo)]
        found += [Problem(doc, number, f'"{m.group(0)}": speaks of how the project was made, not '
                          "of the project") for m in HISTORY.finditer(line)]
    prose = outside_fences(text)
    for offset, msg in section_problems(prose, doc, repo):
        found.append(Problem(doc, prose.count("\n", 0, offset) + 1, msg))
    return sorted(set(found))


def documents(repo):
    return sorted(p for p in repo.files if any(fnmatch.fnmatchcase(p, g) for g in DOCUMENTS))


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    parser.add_argument("-v", action="store_true", help="a line per document")
    parser.add_argument("--root", default=os.path.join(os.path.dirname(__file__), "..", ".."))
    args = parser.parse_args(argv[1:])
    try:
        repo = Repository.load(os.path.abspath(args.root))
        problems = []
        for doc in documents(repo):
            found = check_document(doc, read(repo.root, doc), repo)
            if args.v:
                print(f"{doc}: {len(found)} dead references")
            problems += found
    except SourceError as e:
        print(f"docs_check: {e}", file=sys.stderr)
        return 2
    for p in problems:
        print(f"docs_check: {p}", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
