"""Paper 1 robot learning: weighted GMM, GMR and DTW against their peers.

* ``WeightedGMM.fit`` vs scikit-learn ``GaussianMixture`` (K = 16, full covariances, 6 x 2000
  two-dimensional {s, f} points): time per EM iteration from the same initial parameters (both run
  the same number of iterations, tol = 0), goal <= sklearn's; plus one default fit of each for
  reference (our time-slice init vs sklearn's k-means init; iteration counts differ).
* ``WeightedGMM.fit`` on paper 1's per-joint shape (6 x 500 {s, f} rows, K = 16) vs
  ``GaussianMixture`` from the same initial parameters with the same tol: whole fits, which run the
  same number of iterations (equal weights make the two EMs the same algorithm).
* GMR of 2000 queries (``repro.mixture.gmr``) vs the ``gmr`` package's ``GMM.predict``.
* DTW path of 7-D series of 2000 x 2400 samples (``repro.align.dtw``) vs dtaidistance's C path
  (``dtw_ndim.warping_path(use_c=True)``), which ours wraps (overhead: validation + path array).
"""

from __future__ import annotations

import warnings

import numpy as np
from _timing import best_time, row

from repro.align import dtw
from repro.mixture import WeightedGMM, gmr

K = 16


def _gmm_data(n_per_demo: int = 2000):
    """Six demonstrations of ``n_per_demo`` {s, f} rows with paper 1's weights."""
    rng = np.random.default_rng(0)
    s = np.tile(np.exp(-np.linspace(0, 1, n_per_demo)), 6)
    f = np.sin(8 * s) * 1e3 + rng.normal(0, 50, s.size) + np.repeat(np.arange(6) * 20.0, n_per_demo)
    X = np.column_stack([s, f])
    w = np.repeat([0.9, 0.8, 0.7, 0.4, 0.3, 0.2], n_per_demo)
    return X, w


def _interleaved(ours, peer, rounds: int) -> tuple[float, float]:
    """Best-of times of two functions measured alternately (a shared machine's load hits both)."""
    best = [float("inf"), float("inf")]
    for _ in range(rounds):
        for k, fn in enumerate((ours, peer)):
            best[k] = min(best[k], best_time(fn, repeat=1))
    return best[0], best[1]


def _paper_shape_fit_row(GaussianMixture, ConvergenceWarning) -> dict:
    """Whole fits on (3000, 2), K = 16, tol 1e-4, both EMs started from our time-slice initialisation."""
    X, _ = _gmm_data(500)
    w = np.ones(len(X))
    start = WeightedGMM(K, init="quantile", max_iter=1).fit(X)
    init = dict(weights=start.weights_, means=start.means_, covariances=start.covariances_)
    ours = WeightedGMM(K, init=init, tol=1e-4)
    peer = GaussianMixture(
        K,
        covariance_type="full",
        tol=1e-4,
        max_iter=ours.max_iter,
        weights_init=init["weights"],
        means_init=init["means"],
        precisions_init=np.linalg.inv(init["covariances"]),
    )

    def sk_fit():
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", ConvergenceWarning)
            peer.fit(X)

    t_ours, t_peer = _interleaved(lambda: ours.fit(X, sample_weight=w), sk_fit, 5)
    return row(
        "WeightedGMM.fit, 3000 x 2 {s, f}, K=16, tol 1e-4",
        t_ours,
        peer="sklearn GaussianMixture, same start and tol",
        peer_s=t_peer,
        goal="<= sklearn per fit",
        met=t_ours <= t_peer and ours.n_iter_ == peer.n_iter_,
        note=f"iterations: ours {ours.n_iter_}, sklearn {peer.n_iter_}",
    )


def run() -> list[dict]:
    import gmr as gmr_package
    from dtaidistance import dtw_ndim
    from sklearn.exceptions import ConvergenceWarning
    from sklearn.mixture import GaussianMixture

    rows = []
    X, w = _gmm_data()
    init_model = WeightedGMM(K, init="quantile", max_iter=1).fit(X)
    init = dict(weights=init_model.weights_, means=init_model.means_, covariances=init_model.covariances_)
    n_iter = 20
    ours = (
        best_time(
            lambda: WeightedGMM(K, init=init, max_iter=n_iter, tol=0.0).fit(X, sample_weight=w), repeat=3
        )
        / n_iter
    )

    def sk_fit():
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", ConvergenceWarning)
            GaussianMixture(
                K,
                covariance_type="full",
                max_iter=n_iter,
                tol=0.0,
                weights_init=init["weights"],
                means_init=init["means"],
                precisions_init=np.linalg.inv(init["covariances"]),
            ).fit(X)

    peer = best_time(sk_fit, repeat=3) / n_iter
    rows.append(
        row(
            "WeightedGMM.fit per EM iteration (K=16, 12000 x 2, weighted)",
            ours,
            peer="sklearn GaussianMixture (unweighted)",
            peer_s=peer,
            goal="<= sklearn per iteration",
            met=ours <= peer,
            note=f"{n_iter} iterations from the same initial parameters",
        )
    )
    ours_fit = WeightedGMM(K, init="quantile")
    t_ours = best_time(lambda: ours_fit.fit(X, sample_weight=w), repeat=1)
    sk = GaussianMixture(K, covariance_type="full", random_state=0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ConvergenceWarning)
        t_sk = best_time(lambda: sk.fit(X), repeat=1)
    rows.append(
        row(
            "WeightedGMM.fit default (quantile init, tol 1e-4)",
            t_ours,
            peer="sklearn GaussianMixture default (k-means init, tol 1e-3)",
            peer_s=t_sk,
            note=f"iterations: ours {ours_fit.n_iter_}, sklearn {sk.n_iter_}; different stopping rules",
        )
    )

    rows.append(_paper_shape_fit_row(GaussianMixture, ConvergenceWarning))

    model = ours_fit
    q = np.linspace(X[:, 0].min(), 1.0, 2000)
    ref = gmr_package.GMM(K, priors=model.weights_, means=model.means_, covariances=model.covariances_)
    t_gmr, t_peer = _interleaved(
        lambda: gmr(model, q, [0], [1]), lambda: ref.predict(np.array([0]), q[:, None]), 7
    )
    rows.append(
        row(
            "gmr predict, 2000 queries (K=16, 1 -> 1)",
            t_gmr,
            peer="gmr 2.0.3 GMM.predict",
            peer_s=t_peer,
            goal="<= gmr",
            met=t_gmr <= t_peer,
            note="ours also returns covariances",
        )
    )

    rng = np.random.default_rng(1)
    a = np.cumsum(rng.standard_normal((2000, 7)), axis=0)
    b = np.cumsum(rng.standard_normal((2400, 7)), axis=0)
    t_dtw, t_c = _interleaved(
        lambda: dtw(a, b), lambda: dtw_ndim.warping_path(a, b, include_distance=True, use_c=True), 5
    )
    rows.append(
        row(
            "dtw path, 7-D, 2000 x 2400 (exact)",
            t_dtw,
            peer="dtaidistance 2.5.1 C warping_path",
            peer_s=t_c,
            goal="~ dtaidistance C (we wrap it)",
            met=t_dtw <= 1.2 * t_c,
            note="pure-Python dtaidistance takes ~20 s here",
        )
    )
    return rows
