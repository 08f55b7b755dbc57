"""The package's import graph: no cycle, and no module imports from a layer above (or beside) it.

Layers, lowest first (an import may only go down): config < physics, bags < data < models <
training, observer < study < ros < bench < cli, demo. Modules of one layer may import each other
(without a cycle); siblings of one rank (physics/bags, training/observer) may not.
"""
import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent / 'contact_estimator'
RANK = {'config': 0, '__init__': 0, 'physics': 1, 'bags': 1, 'data': 2, 'models': 3, 'training': 4,
        'observer': 4, 'study': 5, 'ros': 6, 'bench': 7, 'cli': 8, 'demo': 8}


def _modules():
    mods = {}
    for path in PACKAGE.rglob('*.py'):
        parts = path.relative_to(PACKAGE.parent).with_suffix('').parts
        name = '.'.join(parts[:-1] if parts[-1] == '__init__' else parts)
        mods[name] = path
    return mods


def _edges(mods):
    edges = {}
    for name, path in mods.items():
        targets = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom) and node.level:
                raise AssertionError(f'{name}: relative import (use absolute imports)')
            if isinstance(node, ast.ImportFrom) and (node.module or '').startswith('contact_estimator'):
                base = node.module
                for alias in node.names:    # `from pkg import module` imports the module
                    sub = f'{base}.{alias.name}'
                    targets.add(sub if sub in mods else base)
            elif isinstance(node, ast.Import):
                targets |= {a.name for a in node.names if a.name.startswith('contact_estimator')}
        edges[name] = {t for t in targets if t in mods and t != name}
    return edges


def _layer(module: str) -> str:
    parts = module.split('.')
    return parts[1] if len(parts) > 1 else '__init__'


def test_every_module_belongs_to_a_known_layer():
    unknown = sorted({_layer(m) for m in _modules()} - set(RANK))
    assert not unknown, f'modules outside the known layers: {unknown} (add them to RANK)'


def test_no_import_goes_up_or_sideways():
    bad = []
    for src, targets in _edges(_modules()).items():
        for dst in targets:
            ls, ld = _layer(src), _layer(dst)
            if ls != ld and ld != '__init__' and not RANK[ld] < RANK[ls]:
                bad.append(f'{src} -> {dst} ({ls} rank {RANK[ls]} -> {ld} rank {RANK[ld]})')
    assert not bad, 'imports against the layer order:\n' + '\n'.join(sorted(bad))


def test_no_import_cycle():
    edges = _edges(_modules())
    # a package face (__init__) imports its own modules: an edge module -> its own package face
    # would be a cycle too, so none is excluded.
    state, stack, cycles = {}, [], []

    def visit(node):
        state[node] = 'open'
        stack.append(node)
        for nxt in sorted(edges.get(node, ())):
            if state.get(nxt) == 'open':
                cycles.append(stack[stack.index(nxt):] + [nxt])
            elif nxt not in state:
                visit(nxt)
        stack.pop()
        state[node] = 'done'

    for node in sorted(edges):
        if node not in state:
            visit(node)
    assert not cycles, 'import cycles:\n' + '\n'.join(' -> '.join(c) for c in cycles)


@pytest.mark.parametrize('face', sorted(n for n in RANK if n not in ('config', '__init__', 'cli', 'demo')))
def test_each_layer_has_a_face_with_all(face):
    init = PACKAGE / face / '__init__.py'
    assert init.is_file(), f'{face}/ has no __init__.py'
    tree = ast.parse(init.read_text())
    assert ast.get_docstring(tree), f'{face}/__init__.py has no docstring'
    names = [t.id for n in tree.body if isinstance(n, ast.Assign) for t in n.targets
             if isinstance(t, ast.Name)]
    if any(isinstance(n, ast.ImportFrom) for n in tree.body):
        assert '__all__' in names, f'{face}/__init__.py imports names but has no __all__'
