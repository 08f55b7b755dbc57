"""House limits of the package's code (issue #14): no function over 80 lines, no module over 400."""
import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parent.parent / 'contact_estimator'
MAX_FUNCTION_LINES = 80
MAX_MODULE_LINES = 400


def _sources():
    return sorted(PACKAGE.rglob('*.py'))


def test_no_module_over_400_lines():
    long = {str(p.relative_to(PACKAGE)): n for p in _sources()
            if (n := p.read_text().count('\n')) > MAX_MODULE_LINES}
    assert not long, f'modules over {MAX_MODULE_LINES} lines: {long}'


def test_no_function_over_80_lines():
    long = []
    for path in _sources():
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                first = min([node.lineno] + [d.lineno for d in node.decorator_list])
                n = node.end_lineno - first + 1
                if n > MAX_FUNCTION_LINES:
                    long.append(f'{path.relative_to(PACKAGE)}:{node.lineno} {node.name} ({n} lines)')
    assert not long, f'functions over {MAX_FUNCTION_LINES} lines:\n' + '\n'.join(long)
