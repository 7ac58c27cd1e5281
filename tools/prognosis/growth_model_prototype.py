#!/usr/bin/env python3
"""Prototype of growth models for the seed 000 leakage prognosis, on campaign indicator streams.

A research tool (issue 12), not part of the engine: a numpy particle filter run on the
temperature- (and supply-) compensated indicator that `ehsa-campaign run` writes per flight
(history_*.csv), scored at t_lambda (lambda = 0.5) as the campaign scores the engine (RA of the
median, alpha-lambda with alpha 0.2 and beta 0.5). Its exponential model reproduces the engine's
per-shape RA on the tuning seeds to within a few points, which is what makes the comparison of
models here meaningful before any of them goes into the core.

Models:
  expo   the engine's GrowthModel (x' = a x, a random walk)
  shape  x' = r, d ln r / d ln x = b: state [x, ln r, b], b estimated with the state (linear
         b = 0, power law t^n b = 1 - 1/n, exponential b -> 1, saturating b < 0 late)
  bank   run_bank(): a bank of fixed-b filters weighted by their evidence (multiple model)

Run only on tuning seeds (101-105):
  ehsa-campaign run --seed 101 ... (or evaluate_campaign.py --seeds 101-105 --out DIR)
  .venv/bin/python tools/prognosis/growth_model_prototype.py DIR
"""
import csv
import glob
import json
import math
import os
import sys

import numpy as np

# Particles that blow up (b > 1, large rates) overflow to inf by design; they fail at once.
np.seterr(over="ignore", divide="ignore", invalid="ignore")

def load(seed_dir):
    d = json.load(open(os.path.join(seed_dir, 'summary.json')))
    ft = d['feature_threshold']
    out = []
    for h in d['histories']:
        if h['kind'] != 'degraded' or not h.get('detected'):
            continue
        rows = list(csv.DictReader(open(os.path.join(seed_dir, h['file']))))
        t = np.array([float(r['usage_h']) for r in rows])
        y = np.array([float(r['indicator']) for r in rows])
        alarm = np.array([int(r['alarm']) for r in rows])
        bit = np.array([int(r['bit_ran']) for r in rows])
        st = np.array([int(r['status']) for r in rows])
        # baseline noise: indicator between flight 101 and onset
        pre = (t < h['onset_h']) & (np.arange(len(t)) >= 101)
        sd0 = float(np.std(y[pre])) if pre.sum() > 5 else 0.02
        ia = int(np.argmax(alarm > 0))
        out.append(dict(h=h, t=t[ia:], y=y[ia:], sd0=sd0, thr=(ft['mean'], ft['sd'], ft['lower'], ft['upper']),
                        rel=ft['failure_indicator_sd'] / ft['failure_indicator_mean'] if 'failure_indicator_mean' in ft else ft['failure_indicator_sd'] / ft['mean']))
    return out

def resample(rng, w):
    n = len(w)
    c = np.cumsum(w); c[-1] = 1.0
    u = (rng.random() + np.arange(n)) / n
    return np.searchsorted(c, u)

class Expo:
    dim = 2
    def __init__(s, p, x0, sd):
        s.p = p; s.x0 = x0; s.sd = sd
    def init(s, rng, n):
        return np.stack([rng.normal(s.x0, s.sd, n), rng.normal(s.p['a0'], s.p['a0sd'], n)])
    def step(s, X, dt, rng, noise=1.0):
        x, a = X
        xn = x * np.exp(a * dt) + s.p['qx'] * math.sqrt(dt) * rng.normal(size=x.shape)
        an = a + noise * s.p['qa'] * math.sqrt(dt) * rng.normal(size=x.shape)
        return np.stack([xn, an])

class Shape:
    """x' = r, d ln r / d ln x = b; state [x, ln r, b]."""
    dim = 3
    def __init__(s, p, x0, sd):
        s.p = p; s.x0 = x0; s.sd = sd
        s.floor = p.get('floor_k', 1.0) * sd
    def init(s, rng, n):
        xf = s.p['xf']
        return np.stack([rng.normal(s.x0, s.sd, n),
                         rng.normal(math.log(xf * s.p['r0rel']), s.p['lsd'], n),
                         rng.normal(s.p['b0'], s.p['b0sd'], n)])
    def step(s, X, dt, rng, noise=1.0):
        x, l, b = X
        xe = np.maximum(x, s.floor)
        h = np.exp(l) * dt / xe
        om = 1.0 - b
        w = 1.0 + om * h
        with np.errstate(all='ignore'):
            u = np.where(np.abs(om) < 1e-9, h, np.where(w > 0, np.log(np.maximum(w, 1e-300)) / np.where(np.abs(om) < 1e-9, 1, om), 50.0))
        u = np.minimum(u, 50.0)
        xn = x + xe * np.expm1(u) + s.p['qx'] * math.sqrt(dt) * rng.normal(size=x.shape)
        ln = l + b * u + noise * s.p['ql'] * math.sqrt(dt) * rng.normal(size=x.shape)
        bn = b + s.p['qb'] * math.sqrt(dt) * rng.normal(size=x.shape)
        bn = np.clip(bn, s.p['bmin'], s.p['bmax'])
        xn = np.minimum(xn, 1e6)
        return np.stack([xn, ln, bn])

def predict(model, X, w, rng, thr, dt, K):
    mean, sd, lo, hi = thr
    n = X.shape[1]
    # threshold per particle: truncated normal
    th = np.clip(rng.normal(mean, sd, n), lo, hi)
    alive = np.ones(n, bool)
    rul = np.full(n, np.inf)
    Y = X.copy()
    for k in range(K + 1):
        hit = alive & (Y[0] >= th)
        rul[hit] = k * dt
        alive &= ~hit
        if not alive.any():
            break
        Y = model.step(Y, dt, rng)
    return rul

def wquantile(v, w, q):
    o = np.argsort(v); v = v[o]; w = w[o]; c = np.cumsum(w)
    return v[np.searchsorted(c, q * c[-1])]

def run(hist, kind, p, n=1000, seed=0, dt_pred=5.0, K=300, scaled=False):
    rng = np.random.default_rng(seed)
    t, y = hist['t'], hist['y']
    sd0 = max(hist['sd0'], 1e-4); rel = hist['rel']
    p = dict(p); p['xf'] = hist['thr'][0]
    M = (Expo if kind == 'expo' else Shape)(p, y[0], sd0)
    X = M.init(rng, n)
    w = np.full(n, 1.0 / n)
    eol = hist['h']['eol_h']; tp = t[0]
    tl = tp + 0.5 * (eol - tp)
    res = None
    for i in range(1, len(t)):
        dt = t[i] - t[i - 1]
        X = M.step(X, dt, rng)
        sd = sd0 + rel * np.abs(X[0])
        lw = -0.5 * ((y[i] - X[0]) / sd) ** 2 - np.log(sd)
        lw += np.log(w)
        lw -= lw.max(); w = np.exp(lw); w /= w.sum()
        if 1.0 / (w ** 2).sum() < 0.5 * n:
            idx = resample(rng, w); X = X[:, idx]; w = np.full(n, 1.0 / n)
        if t[i] >= tl:
            true_rul = eol - t[i]
            dtp = dt_pred
            if scaled:
                # pilot: mean-state deterministic rollout to get the scale
                dtp = p['scale_dt']
            rul = predict(M, X, w, rng, hist['thr'], dtp, K)
            if scaled:
                fin = np.isfinite(rul)
                med = wquantile(np.where(fin, rul, 1e12), w, 0.5)
                dtp = max(0.5, min(50.0, 3.0 * med / K)) if med < 1e11 else 50.0
                rul = predict(M, X, w, rng, hist['thr'], dtp, K)
            rs = np.where(np.isfinite(rul), rul, 1e12)
            med = wquantile(rs, w, 0.5)
            inband = w[(rs >= 0.8 * true_rul) & (rs <= 1.2 * true_rul)].sum()
            ra = 1 - abs(med - true_rul) / true_rul if med < 1e11 else 0.0
            res = dict(ra=ra, err=(med - true_rul) / (eol - hist['h']['onset_h']) if med < 1e11 else float('nan'), al=inband >= 0.5, inband=inband,
                       b=float((w * X[2]).sum()) if X.shape[0] > 2 else float('nan'))
            break
    return res

def evaluate(hists, kind, p, **kw):
    rows = []
    for H in hists:
        r = run(H, kind, p, **kw)
        if r is None:
            continue
        rows.append((H['h']['shape'], r))
    ras = [r['ra'] for _, r in rows]
    al = sum(r['al'] for _, r in rows)
    errs = [r['err'] for _, r in rows if r['err'] == r['err']]
    by = {}
    for s, r in rows:
        by.setdefault(s, []).append(r['ra'])
    return dict(ra=np.mean(ras), al=f"{al}/{len(rows)}", med_err=float(np.median(errs)),
                shapes={s: round(float(np.mean(v)), 3) for s, v in by.items()},
                inband=round(float(np.mean([r['inband'] for _, r in rows])), 3))

def run_bank(H, models, n=1000, seed=0, forget=1.0):
    rng = np.random.default_rng(seed)
    t, y = H['t'], H['y']; sd0 = max(H['sd0'], 1e-4); rel = H['rel']
    K = len(models); nk = n // K
    Ms, Xs, ws = [], [], []
    for kind, p in models:
        p = dict(p); p['xf'] = H['thr'][0]
        M = (Expo if kind == 'expo' else Shape)(p, y[0], sd0)
        Ms.append(M); Xs.append(M.init(rng, nk)); ws.append(np.full(nk, 1.0/nk))
    logev = np.zeros(K)
    eol = H['h']['eol_h']; tl = t[0] + 0.5*(eol - t[0])
    for i in range(1, len(t)):
        dt = t[i]-t[i-1]
        for k in range(K):
            X = Ms[k].step(Xs[k], dt, rng)
            sd = sd0 + rel*np.abs(X[0])
            ll = -0.5*((y[i]-X[0])/sd)**2 - np.log(sd)
            m = ll.max(); lik = np.exp(ll - m)
            ev = (ws[k]*lik).sum()
            logev[k] = forget*logev[k] + m + np.log(ev)
            w = ws[k]*lik; w /= w.sum()
            if 1/(w**2).sum() < 0.5*nk:
                idx = resample(rng, w); X = X[:, idx]; w = np.full(nk, 1.0/nk)
            Xs[k] = X; ws[k] = w
        if t[i] >= tl:
            pm = np.exp(logev - logev.max()); pm /= pm.sum()
            ruls, wts = [], []
            for k in range(K):
                r = predict(Ms[k], Xs[k], ws[k], rng, H['thr'], 5.0, 300)
                ruls.append(np.where(np.isfinite(r), r, 1e12)); wts.append(ws[k]*pm[k])
            rs = np.concatenate(ruls); w = np.concatenate(wts)
            true = eol - t[i]
            med = wquantile(rs, w, 0.5)
            inband = w[(rs >= 0.8*true) & (rs <= 1.2*true)].sum()
            return dict(ra=1-abs(med-true)/true if med < 1e11 else 0.0, err=(med-true)/(eol-H['h']['onset_h']) if med < 1e11 else float('nan'), al=inband >= 0.5, inband=inband, pm=pm)

def ev_bank(hists, models, **kw):
    rows = [(H['h']['shape'], run_bank(H, models, **kw)) for H in hists]
    rows = [(s, r) for s, r in rows if r]
    by = {}
    for s, r in rows: by.setdefault(s, []).append(r['ra'])
    pm = {}
    for s, r in rows: pm.setdefault(s, []).append(r['pm'])
    return dict(ra=round(float(np.mean([r['ra'] for _, r in rows])),3), al='%d/%d' % (sum(r['al'] for _, r in rows), len(rows)),
                med_err=round(float(np.nanmedian([r['err'] for _, r in rows])),3), shapes={s: round(float(np.mean(v)),3) for s, v in by.items()},
                pm={s: np.round(np.mean(v,0),2).tolist() for s, v in pm.items()})

def shape_p(**kw):
    p = dict(qx=4e-3 * 0.35, r0rel=1 / 300.0, lsd=1.5, b0=0.5, b0sd=0.4, ql=0.01, qb=0.005, bmin=-1.0, bmax=1.3, floor_k=1.0)
    p.update(kw)
    return p


if __name__ == '__main__':
    dirs = sorted(glob.glob(sys.argv[1] + '/seed_*'))
    hists = [h for d in dirs for h in load(d)]
    print(len(hists), 'histories')
    base = dict(a0=0.0, a0sd=0.02, qx=4e-3 * 0.35, qa=1e-4)
    print('expo', evaluate(hists, 'expo', base))
    print('shape', evaluate(hists, 'shape', shape_p(ql=0.001, qx=4e-4, qb=0.002, b0=0.7, b0sd=0.5)))
    fixb = lambda b: ('shape', shape_p(ql=0.003, qx=4e-4, qb=0.0, b0=b, b0sd=0.0))
    print('bank b = 0, 0.5, 1', ev_bank(hists, [fixb(0.0), fixb(0.5), fixb(1.0)]))
