"""Number and table formatting of the study report, and the names of its models."""
import math
from typing import List, Optional, Sequence

DASH = '—'

# Models of the report, in table order: the learned ones (study cells) and the classical
# estimators (rows computed on the same test samples, see study.classical).
LEARNED = ('data', 'pinn', 'pinn_penalty', 'pinn_hard')
PHYSICS = ('pinn', 'pinn_penalty', 'pinn_hard')
CLASSICAL = ('raw', 'savgol', 'lsq_sim', 'known_sim', 'observer')
METHOD_NAMES = {'data': 'data-only', 'pinn': 'PINN', 'pinn_penalty': 'PINN+penalty',
                'pinn_hard': 'PINN+hard cone', 'ude': 'UDE',
                'raw': 'raw measurement', 'savgol': 'causal Savitzky–Golay',
                'lsq_sim': 'per-material LS c_n fit + simulation',
                'known_sim': 'known-parameter simulation (floor)',
                'observer': 'observer (LuGre EKF, c_n adapted online)'}


# ----------------------------------------------------------------------------- formatting
def fmt(m, s=None, n=None, digits=3, full_n=None) -> str:
    if m is None or not math.isfinite(m):
        return DASH
    text = f'{m:.{digits}g}'
    if s is not None and math.isfinite(s) and (n is None or n > 1):
        text += f' ± {s:.2g}'
    if n is not None and full_n is not None and n < full_n:
        text += f' (n={n})'
    return text


def fmt_pct(m, s=None, n=None, full_n=None, digits=1) -> str:
    if m is None or not math.isfinite(m):
        return DASH
    m = 0.0 if round(m, digits) == 0 else m          # no '-0.0 %'
    text = f'{m:.{digits}f}'
    if s is not None and math.isfinite(s) and (n is None or n > 1):
        text += f' ± {s:.{digits}f}'
    text += ' %'
    if n is not None and full_n is not None and n < full_n:
        text += f' (n={n})'
    return text


def fmt_paper(value: Optional[float], pct: bool = False, derived: bool = False) -> str:
    """A paper value as printed ('—' where the paper gives none); `derived`: computed from the
    paper's table values (marked with *)."""
    if value is None:
        return DASH
    if derived:
        value = 0.0 if round(value, 1) == 0 else value
        return f'{value:.1f} %*' if pct else f'{value:.3g}*'
    return f'{value:g} %' if pct else f'{value:g}'


def signed_pct(x, digits=1) -> str:
    """A change in % with its sign ('+3.2 %', '−58.0 %'); '—' for None or NaN."""
    if x is None or not math.isfinite(x):
        return DASH
    x = 0.0 if round(x, digits) == 0 else x
    return f'{x:+.{digits}f} %'


def variant_name(method, coll) -> str:
    return METHOD_NAMES.get(method, method) + ('' if coll == 'none' else f' [{coll}]')


def cond_name(cond) -> str:
    return f'{cond[0]}, σ={cond[1]:g}, {cond[2]}'


def md_table(header: Sequence[str], rows: List[Sequence[str]]) -> str:
    if not rows:
        return '_no cells of this kind in these results_'
    lines = ['| ' + ' | '.join(header) + ' |', '|' + '|'.join('---' for _ in header) + '|']
    lines += ['| ' + ' | '.join(str(c) for c in row) + ' |' for row in rows]
    return '\n'.join(lines)


def band_text(values) -> str:
    if isinstance(values, (list, tuple)) and len(values) == 2:
        return f'{values[0]:g}–{values[1]:g}'
    return DASH if values is None else f'{values:g}'
