"""Numbers as users write them: a float, or arithmetic on numbers (what yade-batch tables need), never eval."""
import ast
import math
import operator

# the arithmetic a number may be written with (a yade-batch table's 1/50, 2*pi): numbers, + - * / ** and brackets, pi
_OPERATORS = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul, ast.Div: operator.truediv,
              ast.Pow: operator.pow}
_NAMES = {'pi': math.pi}


def _arithmetic(node):
    if isinstance(node, ast.Expression):
        return _arithmetic(node.body)
    if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)) and not isinstance(node.value, bool):
        return float(node.value)
    if isinstance(node, ast.Name) and node.id in _NAMES:
        return _NAMES[node.id]
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.UAdd, ast.USub)):
        x = _arithmetic(node.operand)
        return x if isinstance(node.op, ast.UAdd) else -x
    if isinstance(node, ast.BinOp) and type(node.op) in _OPERATORS:
        a, b = _arithmetic(node.left), _arithmetic(node.right)
        if isinstance(node.op, ast.Pow) and (abs(b) > 400 or abs(a) > 1e100):
            raise OverflowError
        return _OPERATORS[type(node.op)](a, b)
    raise ValueError


def number(value):
    """A float from a number, or from arithmetic on numbers (1/50, 2*pi, 10**4), else None. Not eval: a name, a call
    or `^` (XOR in Python, so 10^4 would be 14) is not a number."""
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return float(value)
    text = str(value).strip()
    try:
        return float(text)
    except (TypeError, ValueError):
        pass
    if len(text) > 200:
        return None
    try:
        x = _arithmetic(ast.parse(text, mode='eval'))
    except (SyntaxError, ValueError, TypeError, ZeroDivisionError, OverflowError, RecursionError):
        return None
    return x if isinstance(x, float) else None


def not_a_number(value):
    """Why value is not a number, for the error line: `^` gets the way to write a power."""
    text = str(value).strip()
    return f" (^ is not a power here: write {text.replace('^', '**')}, or 1e4 for 10**4)" if '^' in text else ''
