"""The training problem (material tensors, rows, loss scales) and the loss terms of every method."""
from typing import Dict, Optional

import numpy as np
import torch

from contact_estimator.data.protocol import Dataset, Samples
from contact_estimator.models.networks import ContactNet
from contact_estimator.models.residuals import (
    RESIDUAL_NAMES,
    AdaptiveResidualWeights,
    cone_penalty,
)
from contact_estimator.physics.lugre import lugre_residuals
from contact_estimator.training.batches import Rows, StencilPlan
from contact_estimator.training.config import COLLOCATIONS


COLLOCATION_MATERIALS = ('all', 'training')


def dense_collocation(dataset: Dataset, materials: str = 'all') -> Samples:
    """The dense collocation rows: every stamp of every material of the dataset (`all`, the
    default: the held-out materials' grids too, their labels unused), or of the materials with
    training rows only (`training`: loss.physics.collocation_materials)."""
    if materials not in COLLOCATION_MATERIALS:
        raise ValueError(f'loss.physics.collocation_materials must be one of '
                         f'{COLLOCATION_MATERIALS}, got {materials!r}')
    coll = dataset.collocation
    if materials == 'all':
        return coll
    return coll.subset(np.isin(coll.material_index, np.unique(dataset.train.material_index)))


class Problem:
    """Everything the losses need: material tensors, train/val/collocation rows, loss scales."""

    def __init__(self, dataset: Dataset, method: str, cfg: dict, collocation: str,
                 device: torch.device = torch.device('cpu')):
        mats = dataset.materials
        self.device = torch.device(device)
        self.n_materials = len(mats)

        def tensor(values):
            return torch.tensor(np.asarray(values), dtype=torch.float32, device=self.device)
        self.desc = tensor(np.array([m.descriptor() for m in mats]))
        self.k = tensor([m.k for m in mats])
        self.c_n = tensor([m.c_n for m in mats])
        self.sigma0 = tensor([m.sigma0 for m in mats])
        self.mu = tensor([m.mu for m in mats])
        self.v_s = tensor([m.v_s for m in mats])
        if len(dataset.train) == 0:
            raise ValueError('dataset has no training samples')
        self.train = Rows(dataset.train, self.device)
        self.val = Rows(dataset.val, self.device) if len(dataset.val) else None
        self.train_mats = torch.unique(self.train.mi)
        # per-material, per-channel std of the training targets: the data-loss normalisation
        scale = torch.ones(self.n_materials, 3, device=self.device)
        for m in self.train_mats.tolist():
            y = self.train.y[self.train.mi == m]
            s = y.std(dim=0, unbiased=False) if len(y) > 1 else y.abs().mean(dim=0)
            scale[m] = torch.clamp(s, min=1e-6)
        self.loss_scale = scale
        # stiffness prior of the output scaling (networks.ContactNet): k_ref = geometric mean k
        power = float(cfg.get('architecture', {}).get('output', {}).get('stiffness_power', 0.0))
        self.k_ref = torch.exp(torch.log(self.k[self.train_mats]).mean())
        prior = (self.k[self.train.mi] / self.k_ref) ** power
        # initial output amplitude (data scaler): max |y / prior| per channel over the training targets
        self.amp0 = torch.clamp((self.train.y[:, :2] * prior[:, None]).abs().max(dim=0).values,
                                min=1e-6)
        phys = cfg.get('loss', {}).get('physics', {})
        if collocation == 'paper':
            self.coll = self.train
            self.coll_is_train = True
        elif collocation == 'dense':
            self.coll = Rows(dense_collocation(dataset, phys.get('collocation_materials', 'all')),
                             self.device)
            self.coll_is_train = False
        else:
            raise ValueError(f'collocation must be one of {COLLOCATIONS}, got {collocation!r}')
        self.dt = float(phys.get('dt', 0.01))
        self.onset_until = float(phys.get('onset_until', 0.0))
        self.onset_dt = float(phys.get('onset_dt', self.dt))
        if self.dt <= 0 or self.onset_dt <= 0 or self.onset_until < 0:
            raise ValueError(f'loss.physics: dt and onset_dt must be > 0 and onset_until >= 0, got '
                             f'dt {self.dt}, onset_dt {self.onset_dt}, onset_until {self.onset_until}')
        self.mass = float(dataset.mass)      # the data's own mass (ContactData.mass)

    def onset(self, rows: Rows):
        """(mask of the rows before loss.physics.onset_until, onset_dt); None when it is 0 (off)."""
        if self.onset_until <= 0:
            return None
        return rows.t < self.onset_until, self.onset_dt

    def stencil(self, rows: Rows):
        """The central-difference step of each collocation row: dt (a float) when
        loss.physics.onset_until is 0, else a tensor with onset_dt at the rows before it."""
        onset = self.onset(rows)
        return self.dt if onset is None else torch.where(onset[0], onset[1], self.dt)


# ---------------------------------------------------------------------------------- losses
class Objective:
    def __init__(self, net: ContactNet, prob: Problem, method: str, cfg: dict):
        self.net, self.p, self.method = net, prob, method
        loss = cfg.get('loss', {})
        con = loss.get('contrastive', {})
        self.con_weight = float(con.get('weight', 0.1))
        self.con_margin = float(con.get('margin', 2.0))
        pen = loss.get('penalty', {})
        self.pen = dict(lambda_ineq=float(pen.get('lambda_ineq', 0.5)),
                        lambda_friction=float(pen.get('lambda_friction', 1.5)),
                        lambda_neg=float(pen.get('lambda_neg', 0.02)))
        self.phys_weight = float(loss.get('physics', {}).get('weight', 1.0))
        # multiplier of the physics weight set by the stage (warm-up ramp 0 -> 1; 1 = off)
        self.phys_ramp = 1.0
        # evaluate each (material, time) point of a physics batch once (see StencilPlan)
        self.dedup = bool(cfg.get('runtime', {}).get('stencil_dedup', True))
        self._full_plan = None
        self.n_evals = 0               # state-net evaluations (rows through the net), for benchmarks
        ad = loss.get('physics', {}).get('adaptive', {})
        bounds = AdaptiveResidualWeights().bounds
        bounds.update({k: tuple(float(x) for x in v) for k, v in (ad.get('bounds') or {}).items()})
        self.weights = AdaptiveResidualWeights(beta=float(ad.get('beta', 0.95)),
                                               eps=float(ad.get('eps', 1e-8)), bounds=bounds)

    def set_problem(self, prob: Problem):
        """Continue on another problem of the same dataset (another collocation: the stage-2
        curriculum, trainer.stage2_collocation); the residual weights are kept."""
        if prob is not self.p:
            self.p, self._full_plan = prob, None

    def plan(self, tr: Rows, c: Rows, full: bool) -> Optional[StencilPlan]:
        """The stencil plan of a physics batch (cached for the full batch); None: no dedup."""
        if not self.dedup:
            return None
        if full:
            if self._full_plan is None:
                self._full_plan = [StencilPlan.build(c, None if self.p.coll_is_train else tr,
                                                      self.p.dt, onset=self.p.onset(c))]
            return self._full_plan[0]
        return StencilPlan.build(c, None if self.p.coll_is_train else tr, self.p.dt,
                                 onset=self.p.onset(c))

    def contrastive(self, e_all):
        e = e_all[self.p.train_mats]
        if len(e) < 2:
            return e_all.sum() * 0.0
        d = torch.cdist(e, e)
        iu = torch.triu_indices(len(e), len(e), offset=1)
        return torch.relu(self.con_margin - d[iu[0], iu[1]]).pow(2).mean()

    def material_terms(self):
        """Per-material embedding (M, D), output scales (M, 3) and cone factor (M,)."""
        e_all, scale_all = self.net.material_terms(self.p.desc)
        return e_all, scale_all, self.net.cone_factor(self.p.desc)

    def predict(self, terms, mi, t):
        """The state (N, 3) of rows (material index mi, time t); counts the evaluations."""
        e_all, scale_all, cone_all = terms
        self.n_evals += len(t)
        return self.net.forward_rows(e_all[mi], scale_all[mi], t, cone_all[mi])

    def data_loss(self, pred, rows: Rows):
        if len(rows) == 0:                 # a collocation-only batch (dense collocation, blocks)
            return pred.sum() * 0.0
        return (((pred - rows.y) / self.p.loss_scale[rows.mi]) ** 2).mean()

    def terms(self, physics: bool, penalty: bool, update_weights: bool = False,
              batch=None) -> Dict[str, torch.Tensor]:
        """Loss terms on the full data, or on `batch` = (train rows, collocation rows)."""
        p, net = self.p, self.net
        mt = self.material_terms()
        e_all, scale_all = mt[0], mt[1]
        out = {'contrastive': self.contrastive(e_all)}
        tr, c = (p.train, p.coll) if batch is None else batch
        if not physics:
            out['data'] = self.data_loss(self.predict(mt, tr.mi, tr.t), tr)
            out['total'] = out['data'] + self.con_weight * out['contrastive']
            return out
        n = len(c)
        h = p.stencil(c)                    # the central-difference step (per row at the onset)
        plan = self.plan(tr, c, full=batch is None)
        if plan is not None:
            y_all = self.predict(mt, plan.mi, plan.t)[plan.index]
        else:
            mi_all = c.mi.repeat(3)
            t_all = torch.cat([c.t - h, c.t, c.t + h])
            if not p.coll_is_train:
                mi_all, t_all = torch.cat([mi_all, tr.mi]), torch.cat([t_all, tr.t])
            y_all = self.predict(mt, mi_all, t_all)
        s_minus, s_0, s_plus = y_all[:n], y_all[n:2 * n], y_all[2 * n:3 * n]
        pred_train = s_0 if p.coll_is_train else y_all[3 * n:]
        out['data'] = self.data_loss(pred_train, tr)
        sc = scale_all[c.mi].detach()
        k = p.k[c.mi]
        if self.method == 'ude':
            damping = net.g(s_0[:, 1], e_all[c.mi])
            r1, r2, r3 = lugre_residuals(s_minus, s_0, s_plus, h, k, None, p.v_s[c.mi], p.mass,
                                         c.f_ext, damping=damping)
        else:
            r1, r2, r3 = lugre_residuals(s_minus, s_0, s_plus, h, k, p.c_n[c.mi], p.v_s[c.mi],
                                         p.mass, c.f_ext)
        f_scale = k * sc[:, 0]
        res = {'r1': r1 / sc[:, 1], 'r2': r2 / f_scale, 'r3': r3 / sc[:, 1]}
        if update_weights:
            self.weights.update(res)
        w = self.weights.weights()
        total = out['data'] + self.con_weight * out['contrastive']
        for name in RESIDUAL_NAMES:
            out[name] = res[name].pow(2).mean()
            total = total + self.phys_ramp * self.phys_weight * w[name] * out[name]
        if penalty:
            f_n = k * s_0[:, 0] / f_scale
            f_t = p.sigma0[c.mi] * s_0[:, 2] / f_scale
            out['penalty'] = cone_penalty(f_n, f_t, p.mu[c.mi], **self.pen)
            total = total + out['penalty']
        out['total'] = total
        return out

    def val_loss(self):
        if self.p.val is None:
            return None
        with torch.no_grad():
            v = self.p.val
            n_evals = self.n_evals            # validation is not counted as training work
            loss = float(self.data_loss(self.predict(self.material_terms(), v.mi, v.t), v))
            self.n_evals = n_evals
            return loss
