#!/usr/bin/env python3
"""Lists import circles between the crate's source files (issue 24): every `crate::a::b`,
`super::x` and `self::x` path in a file is resolved to the module file it names, and the
strongly connected components of that graph with more than one file are printed. Exit 1 when
there is one. Test modules (`#[cfg(test)] mod tests { ... }` blocks and `tests/` folders) are
left out: a test may reach anywhere."""
import os, re, sys

SRC = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src")

def module_of(path):
    rel = os.path.relpath(path, SRC)[:-3].split(os.sep)
    if rel[-1] in ("mod", "lib"):
        rel = rel[:-1]
    return tuple(rel)

files = {}
for root, _, names in os.walk(SRC):
    for n in names:
        if n.endswith(".rs") and n != "main.rs":
            p = os.path.join(root, n)
            if "/tests/" in p.replace(os.sep, "/") or n == "tests.rs":
                continue
            files[module_of(p)] = p

def strip_tests(text):
    # Drops `#[cfg(test)]` items (a `mod tests { ... }` block, by brace matching).
    out, i = [], 0
    for m in re.finditer(r"#\[cfg\(test\)\]\s*(pub\s+)?mod\s+\w+\s*\{", text):
        if m.start() < i:
            continue
        out.append(text[i:m.start()])
        depth, j = 1, m.end()
        while j < len(text) and depth:
            depth += {"{": 1, "}": -1}.get(text[j], 0)
            j += 1
        i = j
    out.append(text[i:])
    return "".join(out)

def resolve(parts):
    # The longest prefix that is a module file.
    for k in range(len(parts), 0, -1):
        if tuple(parts[:k]) in files:
            return tuple(parts[:k])
    return None

edges = {m: set() for m in files}
path_re = re.compile(r"\b(crate|super|self)((?:::\w+)+)")
group_re = re.compile(r"\b(crate|super|self)((?:::\w+)*)::\{([^;]*?)\}", re.S)
for mod, p in files.items():
    text = strip_tests(open(p, encoding="utf-8").read())
    text = re.sub(r"//[^\n]*", "", text)
    is_dir_mod = os.path.basename(p) in ("mod.rs", "lib.rs")
    def base(kind):
        if kind == "crate":
            return []
        here = list(mod) if is_dir_mod else list(mod[:-1])
        if kind == "self":
            return list(mod)
        return here
    refs = []
    for m in group_re.finditer(text):
        head = [x for x in m.group(2).split("::") if x]
        for item in re.split(r"[,\s]+", m.group(3)):
            item = item.split("::")[0].strip("{} ")
            if item and item != "self":
                refs.append((m.group(1), head + [item]))
            elif item == "self":
                refs.append((m.group(1), head))
    for m in path_re.finditer(text):
        refs.append((m.group(1), [x for x in m.group(2).split("::") if x]))
    # `pub use child::Item` in a module file: naming the module names the child.
    if is_dir_mod:
        for m in re.finditer(r"\bpub\s+use\s+(\w+)::", text):
            if m.group(1) not in ("crate", "super", "self"):
                refs.append(("self", [m.group(1)]))
    for kind, parts in refs:
        b = base(kind)
        while parts and parts[0] == "super":
            b = b[:-1]
            parts = parts[1:]
        # The crate root's re-exports (`crate::Error`, `crate::Result`) are error.rs's.
        if not b and parts and parts[0] in ("Error", "Result"):
            parts = ["error"] + parts
        target = resolve(b + parts)
        if target and target != mod and target != ():
            # A parent module file only re-exports: depend on it only when naming it alone.
            edges[mod].add(target)

# Tarjan's strongly connected components.
index, low, stack, on, sccs, counter = {}, {}, [], set(), [], [0]
sys.setrecursionlimit(10000)
def visit(v):
    index[v] = low[v] = counter[0]; counter[0] += 1
    stack.append(v); on.add(v)
    for w in edges[v]:
        if w not in index:
            visit(w); low[v] = min(low[v], low[w])
        elif w in on:
            low[v] = min(low[v], index[w])
    if low[v] == index[v]:
        comp = []
        while True:
            w = stack.pop(); on.discard(w); comp.append(w)
            if w == v:
                break
        if len(comp) > 1:
            sccs.append(comp)
for v in edges:
    if v not in index:
        visit(v)
for c in sccs:
    print(f"circle of {len(c)} files:")
    for m in sorted(c):
        print("   ", "::".join(m), "->", ", ".join("::".join(t) for t in sorted(edges[m]) if t in c))
print(f"{len(files)} files, {sum(map(len, edges.values()))} imports, {len(sccs)} circle(s)")
sys.exit(1 if sccs else 0)
