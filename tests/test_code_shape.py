"""The shape of the code in src/gaitforge: no function over 80 lines, and no numba kernel taking more than 8
positional parameters (a kernel's state travels as named tuples of arrays, which numba takes as one argument).

Page templates are excepted by being templates: a page's prose lives in a template file
(``studies/templates/*.md``), which this test does not read; every Python function is measured."""

import ast
from pathlib import Path

SRC = Path(__file__).resolve().parents[1] / "src" / "gaitforge"
#: The longest function, in lines from its ``def`` to its last line (docstring and nested functions included).
MAX_FUNCTION_LINES = 80
#: The most positional parameters of a numba kernel.
MAX_KERNEL_PARAMETERS = 8
#: Decorators that make a numba kernel, by their last dotted name: ``@njit``, ``@numba.njit(cache=True)``, ``@jit``.
KERNEL_DECORATORS = {"njit", "jit"}


def functions():
    """(path relative to src/gaitforge, function node) for every function and method in the package."""
    for path in sorted(SRC.rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                yield path.relative_to(SRC).as_posix(), node


def length(node: ast.FunctionDef) -> int:
    return node.end_lineno - node.lineno + 1


def is_kernel(node: ast.FunctionDef) -> bool:
    for d in node.decorator_list:
        target = d.func if isinstance(d, ast.Call) else d
        name = target.attr if isinstance(target, ast.Attribute) else getattr(target, "id", "")
        if name in KERNEL_DECORATORS:
            return True
    return False


def positional(node: ast.FunctionDef) -> int:
    return len(node.args.posonlyargs) + len(node.args.args)


def test_no_function_is_over_80_lines():
    long = [f"{path}:{f.name}:{length(f)}" for path, f in functions() if length(f) > MAX_FUNCTION_LINES]
    assert not long, f"functions over {MAX_FUNCTION_LINES} lines (file:function:lines): " + ", ".join(long)


def test_no_numba_kernel_takes_more_than_8_positional_parameters():
    wide = [f"{path}:{f.name}:{positional(f)}" for path, f in functions()
            if is_kernel(f) and positional(f) > MAX_KERNEL_PARAMETERS]
    assert not wide, (f"numba kernels with over {MAX_KERNEL_PARAMETERS} positional parameters "
                      "(file:kernel:parameters): " + ", ".join(wide))


def test_the_measures_see_decorated_kernels_and_count_every_line():
    tree = ast.parse("import numba\n"
                     "@numba.njit(cache=True)\n"
                     "def k(a, b, /, c, *, d):\n"
                     "    '''doc'''\n"
                     "    return a\n"
                     "@njit\n"
                     "def m(x):\n"
                     "    return x\n"
                     "def plain(a, b, c, d, e, f, g, h, i):\n"
                     "    pass\n")
    k, m, plain = (n for n in tree.body if isinstance(n, ast.FunctionDef))
    assert is_kernel(k) and is_kernel(m) and not is_kernel(plain)
    assert positional(k) == 3 and positional(plain) == 9
    assert length(k) == 3 and length(plain) == 2
    assert any(is_kernel(f) for _, f in functions())  # the package has kernels, and they are seen
