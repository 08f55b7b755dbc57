"""The run section of the report: cells done and missing, wall times, where and with what code
the cells were trained."""
from contact_estimator.study.results import Results


class CellCounts:
    """The cells of a results.json: done, and missing from its grid."""

    def __init__(self, results: dict):
        cells = results.get('cells') or {}
        self.ok = [c for c in cells.values() if c.get('status') == 'ok']
        self.grid = results.get('grid_cells') or []
        self.missing = [c for c in self.grid if (cells.get(c) or {}).get('status') != 'ok']

    def provenance(self) -> str:
        """'commit, code hash (n cells)' of the cells, sorted."""
        keys = {(x.get('git_commit'), x.get('code_hash')) for x in self.ok}
        counts = {k: sum(1 for x in self.ok if (x.get('git_commit'), x.get('code_hash')) == k)
                  for k in keys}
        return ', '.join(f'{c} ({n} cells)' for c, n in sorted(counts.items(),
                                                                key=lambda kv: str(kv[0])))


def _load(r: dict) -> str:
    load = r.get('load')
    return f'; machine load {load[0]:g} → {load[1]:g}' if load else ''


def run_log_text(runs) -> str:
    return ''.join(f'; run {i + 1}: {r["ok"]} cells in {r["wall_s"] / 60:.1f} min on {r["workers"]} '
                   f'worker(s) ({r["ok"] / max(r["wall_s"] / 60, 1e-9):.1f} cells/min{_load(r)})'
                   for i, r in enumerate(runs or []))


def stage1_sharing(results: dict) -> dict:
    """The shared stage 1 of the done cells: trainings (groups), the cells that used one, the
    stage-1 seconds spent, and those every cell training its own would have spent (each cell
    records the seconds of the stage 1 it continued from)."""
    groups, shared, spent, unshared = {}, 0, 0.0, 0.0
    for info in (results.get('cells') or {}).values():
        if info.get('status') != 'ok' or 'stage1_s' not in info or info.get('derived_from'):
            continue         # a derived pinn_hard cell ran no stage 1 (derived_text)
        unshared += info['stage1_s']
        if info.get('stage1_shared'):
            shared += 1
            groups[info['stage1_group']] = info['stage1_s']
        else:
            spent += info['stage1_s']
    return {'trainings': len(groups), 'cells': shared, 'seconds': spent + sum(groups.values()),
            'unshared_seconds': unshared}


def stage1_text(results: dict) -> str:
    s1 = stage1_sharing(results)
    if not s1['cells']:
        return ''
    saved = s1['unshared_seconds'] - s1['seconds']
    return (f'- Stage 1 (data-only pretraining) shared per (density, noise, scope, seed): '
            f'{s1["trainings"]} stage-1 trainings for {s1["cells"]} cells, '
            f'{s1["seconds"] / 60:.1f} min of stage 1 instead of {s1["unshared_seconds"] / 60:.1f} '
            f'min (every cell its own): {saved / 60:.1f} min of compute saved')


def derived_text(results: dict) -> str:
    """The pinn_hard cells derived from their PINN cell, and the training time that saved."""
    cells = results.get('cells') or {}
    derived = [i for i in cells.values() if i.get('status') == 'ok' and i.get('derived_from')]
    if not derived:
        return ''
    saved = sum(float((cells.get(i['derived_from']) or {}).get('train_s', 0.0)) for i in derived)
    return (f'- {len(derived)} pinn_hard cells derived from the PINN cell of their group and '
            f'collocation (the same weights, the cone at the output; not trained again): '
            f'{saved / 60:.1f} min of training saved')


def run_lines(results: dict, R: Results, counts: CellCounts) -> list:
    cfg, grid = R.cfg, R.cfg.get('grid') or {}
    missing = counts.missing
    wall = sum(c.get('wall_s', 0) for c in counts.ok)
    vers = results.get('versions') or {}
    lines = [
        '## Run', '',
        f'- Study config hash `{results.get("config_hash")}`'
        + (' — **quick preset (smoke run, not for conclusions)**' if cfg.get('quick') else ''),
        f'- Grid: densities {grid.get("densities")}, noise σ {grid.get("noise")}, scopes '
        f'{grid.get("scopes")}, methods {grid.get("methods")}, collocation '
        f'{grid.get("collocation")}, seeds {grid.get("seeds")}; UDE conditions '
        f'{(cfg.get("ude") or {}).get("conditions")}',
        '- Single-seed numbers are shown without ± (no spread to report).' if len(R.seeds) < 2 else
        '- Spread: ± is the sample std over the seeds of a cell.',
        f'- Cells: {len(counts.ok)} done, {len(missing)} of this grid missing or failed'
        + (f' ({", ".join(missing[:10])}{"…" if len(missing) > 10 else ""})' if missing else '')
        + f'; summed cell wall time {wall / 60:.1f} min' + run_log_text(results.get('runs')),
    ]
    lines += [text for text in (stage1_text(results), derived_text(results)) if text]
    lines += [
        '- Cells trained at (git commit, models-code hash): ' + counts.provenance(),
        f'- Training preset: {(cfg.get("training") or {}).get("preset")}; versions: '
        + ', '.join(f'{k} {v}' for k, v in vers.items()),
        '',
    ]
    return lines
