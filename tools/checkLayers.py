#!/usr/bin/env python3
"""Checks that the code's folders keep their layers (docs/ARCHITECTURE.md).

Every module (a folder of demCore/src, or coupling/models, coupling/demFoam) sits on the layer
that docs/layers.txt gives it, lowest first. A quoted #include may only reach a module on the
same layer or below; the few stated exceptions are listed there with their reason. Modules must
not include each other in a loop. Exit status 1, with every offending include named, otherwise.

    tools/checkLayers.py [--graph]     # --graph: print the module graph and each module's layer
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
LAYERS = ROOT / "docs" / "layers.txt"
SOURCES = [ROOT / "demCore" / "src", ROOT / "coupling"]
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def read_layers():
    """Module -> layer number, and the allowed upward includes {(file, header): reason}."""
    layer, allowed = {}, {}
    for n, raw in enumerate(LAYERS.read_text().splitlines(), 1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        if line.startswith("allow "):
            # allow <including file> -> <included header> : reason
            m = re.match(r"allow\s+(\S+)\s*->\s*(\S+)\s*:\s*(.+)", line)
            if not m:
                sys.exit(f"{LAYERS}:{n}: expected 'allow FILE -> HEADER : reason'")
            allowed[(m.group(1), m.group(2))] = m.group(3)
            continue
        m = re.match(r"(\d+)\s*:\s*(.+)", line)
        if not m:
            sys.exit(f"{LAYERS}:{n}: expected 'LAYER: module module ...'")
        for mod in m.group(2).split():
            if mod in layer:
                sys.exit(f"{LAYERS}:{n}: module '{mod}' is on two layers")
            layer[mod] = int(m.group(1))
    return layer, allowed


def module_of(path):
    """The module a source file or an include path belongs to ('walls', 'coupling/models')."""
    rel = str(path)
    for src, prefix in ((ROOT / "demCore" / "src", ""), (ROOT / "coupling", "coupling/")):
        try:
            rel = str(pathlib.Path(path).resolve().relative_to(src))
        except ValueError:
            continue
        parts = rel.split("/")
        return prefix + parts[0] if len(parts) > 1 else prefix + "(top)"
    return None


def main():
    layer, allowed = read_layers()
    problems, used_allow = [], set()
    graph = {}
    for src in SOURCES:
        for f in sorted(src.rglob("*")):
            if f.suffix not in (".hpp", ".cpp", ".H", ".C"):
                continue
            mod = module_of(f)
            rel = str(f.relative_to(ROOT))
            if mod not in layer:
                problems.append(f"{rel}: module '{mod}' has no layer in {LAYERS.name}")
                continue
            for n, line in enumerate(f.read_text().splitlines(), 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                inc = m.group(1)
                target = None
                if (ROOT / "demCore" / "src" / inc).exists():
                    target = module_of(ROOT / "demCore" / "src" / inc)
                elif (f.parent / inc).exists():
                    target = module_of(f.parent / inc)
                elif (ROOT / "coupling" / "models" / inc).exists():  # on coupling's include path
                    target = module_of(ROOT / "coupling" / "models" / inc)
                if target is None or target == mod:
                    continue  # OpenFOAM's own headers, or a file of the same module
                if target not in layer:
                    problems.append(f"{rel}:{n}: includes {inc} of module '{target}', which has no layer")
                    continue
                graph.setdefault(mod, set()).add(target)
                if layer[target] > layer[mod]:
                    key = (rel, inc)
                    if key in allowed:
                        used_allow.add(key)
                    else:
                        problems.append(
                            f"{rel}:{n}: includes {inc}: '{mod}' (layer {layer[mod]}) reaches up "
                            f"to '{target}' (layer {layer[target]})")
    # loops between modules (depth-first search for a back edge)
    state = {}

    def visit(m, path):
        state[m] = 1
        for t in sorted(graph.get(m, ())):
            if state.get(t) == 1:
                problems.append("include loop: " + " -> ".join(path[path.index(t):] + [t]))
            elif t not in state:
                visit(t, path + [t])
        state[m] = 2

    for m in sorted(graph):
        if m not in state:
            visit(m, [m])
    for key in sorted(set(allowed) - used_allow):
        problems.append(f"{LAYERS.name}: 'allow {key[0]} -> {key[1]}' is not needed any more")
    if "--graph" in sys.argv:
        for m in sorted(layer, key=lambda k: (layer[k], k)):
            print(f"{layer[m]:2d} {m:20s} -> {', '.join(sorted(graph.get(m, ())))}")
    ups = len(used_allow)
    if problems:
        print("\n".join(problems))
        print(f"{len(problems)} layering problem(s)")
        return 1
    print(f"{len(layer)} modules on {len(set(layer.values()))} layers, no include loops, "
          f"{ups} stated upward include(s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
