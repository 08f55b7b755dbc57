"""The method section of the report: what was trained and measured, and — once — the paper's
ambiguities that change a number, with the choice this study made for each."""
from typing import Dict, List

from contact_estimator.study.paper import Paper
from contact_estimator.study.results import Results

METRICS = (
    'MAE against the noise-free ground truth on the test split (training materials; in '
    'extrapolation the window t > split time); RMS residual = unscaled RMS over R1, R2, R3 of the '
    'predictions at the test timestamps (central differences, Δt = {dt} s, true c_n and m); '
    'violations = share of test samples with |F_t| > μ|F_n| + {eps} N; nMAE = MAE / std of the '
    'material\'s ground-truth δ (scale-free, to compare materials of different stiffness); '
    'zero-shot = every sample of materials 3, 6, 9 (never trained on).')


def train_sizes(results: dict) -> Dict[str, List[int]]:
    """{density: sorted distinct n_train} of the interpolation cells."""
    out: Dict[str, set] = {}
    for info in (results.get('cells') or {}).values():
        cell = info.get('cell') or {}
        if info.get('status') == 'ok' and cell.get('scope') == 'interp' and 'n_train' in info:
            out.setdefault(cell['density'], set()).add(int(info['n_train']))
    return {k: sorted(v) for k, v in out.items()}


def _sizes(sizes: Dict[str, List[int]], density: str) -> str:
    vals = sizes.get(density) or []
    if not vals:
        return '—'
    return str(vals[0]) if len(vals) == 1 else f'{vals[0]}–{vals[-1]}'


def _ratio(sizes: Dict[str, List[int]], paper: dict) -> str:
    parts = [f'{sizes[d][0] / paper[d]:.1f}× the paper\'s {d}' for d in ('dense', 'sparse')
             if sizes.get(d) and paper.get(d)]
    return ': ' + ', '.join(parts) if parts else ''


def truth_text(results: dict) -> str:
    """The ground truth's loss of contact (share of δ < 0) and its cone violations, if recorded."""
    truth = results.get('truth') or {}
    neg = truth.get('delta_negative_share') or {}
    if not neg:
        return ''
    lo, hi = min(neg.values()), max(neg.values())
    span = truth.get('delta_negative_t') or []
    return (f' With m = {truth.get("mass")} kg the paper\'s forcing does make δ negative: '
            f'{100 * lo:.1f}–{100 * hi:.1f} % of every trajectory'
            + (f' (t ≈ {span[0]:.2f}–{span[1]:.2f} s)' if len(span) == 2 else '')
            + ' — loss of contact, which the paper says its forcing avoids; the ground truth '
            'leaves the cone only at the two sign changes of δ (F_n = kδ ≈ 0 while |σ0 z| ≈ σ0 '
            'v_s), which sets the violation floor of Table 1c.')


def ambiguities(results: dict, R: Results, P: Paper) -> List[str]:
    ds = (R.cfg.get('dataset') or {})
    mass = (ds.get('physics') or {}).get('mass', '—')
    noise = ds.get('noise') or {}
    dt = (ds.get('time') or {}).get('dt', 0.01)
    factor = (ds.get('split') or {}).get('sparse_factor', 10)
    n_paper = P.text('n_train') or {}
    sizes = train_sizes(results)
    force, viol = P.max_force_reduction(), P.max_penalty_reduction()
    force_s = P.max_force_reduction(('sparse',))
    cell = P.table2_cell()
    return [
        f'1. **Training-set size.** The paper has N = {n_paper.get("dense")} dense and N ≈ '
        f'{n_paper.get("sparse")} sparse "after {P.text("sparse_factor")}× subsampling", 117 per '
        f'regular material. 819 = 7 × 117, and 117 is 70 % of 167 samples — a Δt ≈ 0.03 s grid, '
        f'not the stated Δt = 0.01 s (501 samples: 351 per material); and 819 / 10 ≈ 82, not 34. '
        f'We follow the stated Δt = {dt:g} s and the {factor}× factor: N = {_sizes(sizes, "dense")}'
        f' dense, {_sizes(sizes, "sparse")} sparse (interpolation){_ratio(sizes, n_paper)}. '
        'Every error number depends on it.',
        f'2. **Mass.** The effective mass m is not given; we use m = {mass} kg. It sets the '
        'dynamics (natural frequency √(k/m), damping ratio c_n / (2√(km))), the loss of contact '
        'below and the scale of R2, so of the RMS residual.' + truth_text(results),
        f'3. **Noise units.** "σ ∈ {{0.01, 0.02}} … applied to all state channels", and "σ = 0.01 '
        'corresponds to roughly 5 % of the mean normal force (≈ 200 N)". Read as an absolute σ '
        'in channel units it is 0.01 m on δ — 10 N of F_n at k = 1000 N/m but 150 N at '
        '15000 N/m — and it would swamp z (|z| ≤ v_s ≤ 0.015). We use noise mode '
        f'`{noise.get("mode", "relative")}`: σ_eff = σ × the std of the channel, per material and '
        'channel (1 % and 2 % of each channel\'s spread).',
        f'4. **Table 2\'s model and condition** are not stated. We put its values beside '
        f'{cell.get("method")} with the paper\'s collocation, {cell.get("density")}, '
        f'σ={cell.get("noise")}, {cell.get("scope")} (its main condition; Fig. 2 shows a PINN). '
        'Its zero-shot δ-MAE (0.0107 m) is 4–7× below Table 3\'s (0.0419–0.0747 m) for the same '
        'metric, so the two tables cannot both be that model; we show our numbers against both.',
        f'5. **The headline percentages\' pairings.** "Force errors reduce by up to 53 %" under '
        f'sparse supervision is a dense cell of Table 7 ({force[0]:.1f} %: F_n MAE, '
        f'{force[1][0]}, σ={force[1][1]:g}, PINN); its sparse cells give at most '
        f'{force_s[0]:.1f} %. "Violations drop by up to 68 %" pairs PINN → PINN + penalty '
        f'({viol[0]:.1f} %), not data-only as the paper\'s Appendix A note says (against '
        'data-only: 38.3 % → 5.5 %, 86 %). "14–29 %" leaves out Table 3\'s −13 % (sparse, '
        'σ = 0.02). The verdicts use the paper\'s own pairings and say which cell a number is.',
        '6. **CV(g_θ) = 0.49** (Table 6) is read as the coefficient of variation of the learned '
        'ĉ_n over materials 1–5: Table 6\'s values give 0.486. Its Mat 2 error (1.2 %) is 1.29 % '
        'from its own ĉ_n. Table 3\'s zero-shot column is read as the regime\'s interpolation '
        'models (the extrapolation models are its last rows, "Extrap. avg.").',
    ]


def method_lines(results: dict, R: Results, P: Paper) -> list:
    ev = R.cfg.get('evaluation') or {}
    eps = ((R.cfg.get('dataset') or {}).get('physics') or {}).get('cone_epsilon', 0.01)
    return (['## Method', '',
             f'- Metrics: {METRICS.format(dt=ev.get("residual_dt", 0.01), eps=eps)}',
             '- Models: data-only, PINN (residuals R1–R3), PINN + soft cone penalty (the paper\'s '
             'Eq. 9–10), PINN + hard cone (|F_t| < μ|F_n| by construction, not in the paper), UDE '
             '(learned c_n); collocation `paper` = residuals at the training timestamps (the '
             'paper\'s), `dense` = also at every unlabelled timestamp. The paper\'s values stand '
             'beside our `paper`-collocation models only.', '',
             '### The paper\'s ambiguities that change a number', '']
            + ambiguities(results, R, P) + [''])
