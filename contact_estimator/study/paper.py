"""The paper's published numbers (the `paper` section of config/study.yaml), looked up per report
cell, and the percentages derived from them the paper's way.

A lookup returns None where the paper gives no value (the report writes '—'). Derived
percentages follow the paper's Appendix A note: relative to data-only within the same regime,
from the row pairs of Tables 1/7 and 3; the violation reductions of §2.3.3/§3.1 (58-68 %) pair the
PINN with the PINN + penalty instead, as the paper's own figures do (20.3 % → 8.6 %, 17.2 % → 5.5 %).
"""
import math
from typing import Dict, List, Optional

from contact_estimator.config import load_yaml

PAPER_METHODS = ('data', 'pinn', 'pinn_penalty')
TABLE7_METRICS = ('mae_delta', 'mae_v', 'mae_f_n', 'mae_f_t', 'rms_residual', 'violation_pct')


def _same_noise(a, b) -> bool:
    return math.isclose(float(a), float(b))


def paper_section(cfg: dict) -> dict:
    """The paper section the report uses: the results' own (a run of this version records it in
    its config), else the package's config/study.yaml (results of an older version, whose
    section held only a few bands)."""
    section = (cfg or {}).get('paper') or {}
    if 'table7' in section:
        return section
    return load_yaml('study')['paper']


class Paper:
    """Cell lookups into the paper's tables (None: the paper gives no value)."""

    def __init__(self, cfg: dict):
        self.raw = paper_section(cfg)

    # ------------------------------------------------------------------ tables
    def table7(self, density, noise, method) -> Optional[dict]:
        for row in self.raw.get('table7') or []:
            if (row['density'] == density and _same_noise(row['noise'], noise)
                    and row['method'] == method):
                return row
        return None

    def table3(self, regime: str, method: str) -> Optional[dict]:
        for row in self.raw.get('table3') or []:
            if row['regime'] == regime and row['method'] == method:
                return row
        return None

    def ablation(self, cond, method: str, coll: str, metric: str) -> Optional[float]:
        """The paper's value of a Table 1 cell: interpolation from Table 7, the δ-MAE of an
        extrapolation condition from Table 3. Only for the paper's own models (collocation at
        the training timestamps: 'paper'; data-only: 'none')."""
        if method not in PAPER_METHODS or coll not in ('none', 'paper'):
            return None
        density, noise, scope = cond
        if scope == 'interp':
            row = self.table7(density, noise, method)
            return None if row is None else row.get(metric)
        if metric == 'mae_delta':
            row = self.table3(regime_key(density, noise), method)
            return None if row is None else row.get('extrap_mae_delta')
        return None

    def table2(self, material: str) -> Optional[dict]:
        for row in self.raw.get('table2') or []:
            if row['material'] == material:
                return row
        return None

    def table2_cell(self) -> dict:
        return dict(self.raw.get('table2_cell') or {})

    def table6(self, material: str) -> Optional[dict]:
        for row in self.raw.get('table6') or []:
            if row['material'] == material:
                return row
        return None

    def quality(self) -> dict:
        return dict(self.raw.get('table6_quality') or {})

    def abstract(self, key: str):
        return (self.raw.get('abstract') or {}).get(key)

    def text(self, key: str):
        return (self.raw.get('text') or {}).get(key)

    def claims(self) -> Dict[str, str]:
        return dict(self.raw.get('claims') or {})

    # ------------------------------------------------------------------ derived
    def gain_pct(self, cond, method: str, metric: str = 'mae_delta') -> Optional[float]:
        """Relative error reduction of `method` against data-only [%] (positive: lower error)."""
        base, val = (self.ablation(cond, 'data', 'none', metric),
                     self.ablation(cond, method, 'paper', metric))
        return pct_change_down(base, val)

    def penalty_reduction_pct(self, cond) -> Optional[float]:
        """Violation reduction PINN → PINN + penalty [%] (the 58-68 % of §3.1)."""
        return pct_change_down(self.ablation(cond, 'pinn', 'paper', 'violation_pct'),
                               self.ablation(cond, 'pinn_penalty', 'paper', 'violation_pct'))

    def penalty_cost_pct(self, cond, metric: str = 'mae_delta') -> Optional[float]:
        """Accuracy cost of the penalty: relative error increase PINN → PINN + penalty [%]."""
        red = pct_change_down(self.ablation(cond, 'pinn', 'paper', metric),
                              self.ablation(cond, 'pinn_penalty', 'paper', metric))
        return None if red is None else -red

    def zero_shot_change_pct(self, regime: str, method: str) -> Optional[float]:
        """Table 3: zero-shot δ-MAE change against data-only [%] (negative: better)."""
        base, row = self.table3(regime, 'data'), self.table3(regime, method)
        if base is None or row is None:
            return None
        red = pct_change_down(base.get('zs_mae_delta'), row.get('zs_mae_delta'))
        return None if red is None else -red

    def extrap_change_pct(self, regime: str, method: str) -> Optional[float]:
        """Table 3: temporal-extrapolation δ-MAE change against data-only [%] (positive: worse)."""
        base, row = self.table3(regime, 'data'), self.table3(regime, method)
        if base is None or row is None:
            return None
        red = pct_change_down(base.get('extrap_mae_delta'), row.get('extrap_mae_delta'))
        return None if red is None else -red

    def interp_conditions(self) -> List[tuple]:
        """The (density, noise, 'interp') conditions of Table 7, in its order."""
        out = []
        for row in self.raw.get('table7') or []:
            cond = (row['density'], float(row['noise']), 'interp')
            if cond not in out:
                out.append(cond)
        return out

    def max_force_reduction(self, densities=('dense', 'sparse')) -> Optional[tuple]:
        """(reduction [%], condition, method) of the largest F_n-MAE reduction against data-only
        over the Table 7 conditions of `densities` (the abstract's "up to 53 %")."""
        best = None
        for cond in self.interp_conditions():
            if cond[0] not in densities:
                continue
            for method in ('pinn', 'pinn_penalty'):
                g = self.gain_pct(cond, method, 'mae_f_n')
                if g is not None and (best is None or g > best[0]):
                    best = (g, cond, method)
        return best

    def max_penalty_reduction(self, densities=('dense', 'sparse')) -> Optional[tuple]:
        """(reduction [%], condition) of the largest violation reduction PINN → PINN + penalty."""
        best = None
        for cond in self.interp_conditions():
            r = self.penalty_reduction_pct(cond) if cond[0] in densities else None
            if r is not None and (best is None or r > best[0]):
                best = (r, cond)
        return best


def regime_key(density: str, noise) -> str:
    """Table 3's regime of a (density, noise): 'dense_0.01', ..."""
    return f'{density}_{float(noise):g}'


def pct_change_down(base, value) -> Optional[float]:
    """100 (base - value) / base, None if either is missing (or base is 0)."""
    if base is None or value is None or not base:
        return None
    return 100.0 * (float(base) - float(value)) / float(base)
