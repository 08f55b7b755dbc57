"""Number and table formatting of the study report."""
import math
from typing import List, Sequence

NA = 'n/a (not in issue)'


DASH = '—'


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
    text = f'{m:.{digits}f}'
    if s is not None and math.isfinite(s) and (n is None or n > 1):
        text += f' ± {s:.{digits}f}'
    text += ' %'
    if n is not None and full_n is not None and n < full_n:
        text += f' (n={n})'
    return text


def variant_name(method, coll) -> str:
    names = {'data': 'data-only', 'pinn': 'PINN', 'pinn_penalty': 'PINN+penalty', 'ude': 'UDE'}
    return names.get(method, method) + ('' if coll == 'none' else f' [{coll}]')


def cond_name(cond) -> str:
    return f'{cond[0]}, σ={cond[1]:g}, {cond[2]}'


def md_table(header: Sequence[str], rows: List[Sequence[str]]) -> str:
    if not rows:
        return '_no cells of this kind in these results_'
    lines = ['| ' + ' | '.join(header) + ' |', '|' + '|'.join('---' for _ in header) + '|']
    lines += ['| ' + ' | '.join(str(c) for c in row) + ' |' for row in rows]
    return '\n'.join(lines)


def paper_value(cfg, key, default=None):
    return (cfg.get('paper') or {}).get(key, default)


def band_text(values) -> str:
    if isinstance(values, (list, tuple)) and len(values) == 2:
        return f'{values[0]:g}–{values[1]:g}'
    return NA if values is None else f'{values}'
