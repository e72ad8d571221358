"""Weighted GMM and GMR (repro.mixture) against scikit-learn, the gmr package and known answers."""

from __future__ import annotations

import warnings

import gmr as gmr_package
import numpy as np
import pytest
from sklearn.exceptions import ConvergenceWarning
from sklearn.mixture import GaussianMixture

from repro.mixture import WeightedGMM, gmr

PAPER_WEIGHTS = np.array([0.9, 0.8, 0.7, 0.4, 0.3, 0.2])


def blobs(seed=1, n=150):
    rng = np.random.default_rng(seed)
    centres = [(0.0, 0.0), (3.0, 1.0), (1.0, 4.0), (4.0, 4.0)]
    return np.concatenate([rng.normal(c, [0.5, 0.8], (n, 2)) for c in centres])


def initial_params(X, K, seed=0):
    rng = np.random.default_rng(seed)
    means = X[rng.choice(len(X), K, replace=False)]
    return dict(weights=np.full(K, 1.0 / K), means=means, covariances=np.stack([np.eye(X.shape[1])] * K))


def assert_same_fit(a, b, atol=1e-8):
    assert a.lower_bound_ == pytest.approx(b.lower_bound_, abs=atol)
    np.testing.assert_allclose(a.weights_, b.weights_, atol=atol)
    np.testing.assert_allclose(a.means_, b.means_, atol=atol)
    np.testing.assert_allclose(a.covariances_, b.covariances_, atol=atol)


@pytest.mark.parametrize("max_iter", [3, 60])
def test_equal_weights_equal_sklearn_from_same_start(max_iter):
    # With weights_init/means_init/precisions_init sklearn's initial M-step (which makes its
    # max_iter=n perform n + 1 M-steps) is overwritten, so both run exactly max_iter EM iterations.
    X = blobs()
    K = 4
    init = initial_params(X, K)
    ours = WeightedGMM(K, init=init, max_iter=max_iter, tol=1e-10).fit(X, sample_weight=np.full(len(X), 0.37))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ConvergenceWarning)
        sk = GaussianMixture(
            K,
            covariance_type="full",
            reg_covar=1e-6,
            tol=1e-10,
            max_iter=max_iter,
            weights_init=init["weights"],
            means_init=init["means"],
            precisions_init=np.linalg.inv(init["covariances"]),
        ).fit(X)
    assert ours.n_iter_ == sk.n_iter_
    assert ours.converged_ == sk.converged_
    assert_same_fit(ours, sk)
    Q = np.random.default_rng(5).normal(2, 2, (50, 2))
    np.testing.assert_allclose(ours.score_samples(Q), sk.score_samples(Q), atol=1e-8)
    np.testing.assert_allclose(ours.predict_proba(Q), sk.predict_proba(Q), atol=1e-8)


def test_integer_weights_equal_duplicated_rows():
    X = blobs(seed=2, n=60)
    counts = np.random.default_rng(0).integers(1, 4, len(X))
    init = initial_params(X, 4, seed=3)
    weighted = WeightedGMM(4, init=init, max_iter=300, tol=1e-12).fit(X, sample_weight=counts)
    duplicated = WeightedGMM(4, init=init, max_iter=300, tol=1e-12).fit(np.repeat(X, counts, axis=0))
    assert weighted.n_iter_ == duplicated.n_iter_
    assert_same_fit(weighted, duplicated, atol=1e-9)


def test_zero_weights_equal_removed_rows():
    X = blobs(seed=4, n=60)
    w = np.ones(len(X))
    w[::3] = 0.0
    init = initial_params(X[w > 0], 4, seed=1)
    weighted = WeightedGMM(4, init=init, max_iter=300, tol=1e-12).fit(X, sample_weight=w)
    removed = WeightedGMM(4, init=init, max_iter=300, tol=1e-12).fit(X[w > 0])
    assert_same_fit(weighted, removed, atol=1e-9)
    # quantile initialisation depends only on the weighted data, so it too ignores removed rows
    q1 = WeightedGMM(4, init="quantile").fit(X, sample_weight=w)
    q2 = WeightedGMM(4, init="quantile").fit(X[w > 0])
    assert_same_fit(q1, q2, atol=1e-9)


def test_offset_copies_follow_the_weighted_mean():
    # Six copies of one curve offset by 0..5, the paper's weights: the regression follows the
    # weighted mean of the offsets, sum(w * i) / sum(w) = 5.6 / 3.3 = 1.697; equal weights give 2.5.
    s = np.linspace(0.0, 1.0, 200)
    curve = np.sin(2 * np.pi * s)
    X = np.concatenate([np.column_stack([s, curve + i]) for i in range(6)])
    w = np.repeat(PAPER_WEIGHTS, s.size)
    expected = np.dot(PAPER_WEIGHTS, np.arange(6)) / PAPER_WEIGHTS.sum()
    assert expected == pytest.approx(1.6970, abs=1e-4)
    q = np.linspace(0.05, 0.95, 50)
    weighted = WeightedGMM(16, init="quantile").fit(X, sample_weight=w)
    equal = WeightedGMM(16, init="quantile").fit(X)
    offset_w = gmr(weighted, q, [0], [1])[0][:, 0] - np.sin(2 * np.pi * q)
    offset_e = gmr(equal, q, [0], [1])[0][:, 0] - np.sin(2 * np.pi * q)
    # measured: weighted mean offset 1.6970 (range 1.686-1.707), equal 2.5000 (2.489-2.511)
    assert np.mean(offset_w) == pytest.approx(expected, abs=0.005)
    assert np.max(np.abs(offset_w - expected)) < 0.03
    assert np.mean(offset_e) == pytest.approx(2.5, abs=0.005)
    assert np.max(np.abs(offset_e - 2.5)) < 0.03


def test_gmr_equals_gmr_package():
    rng = np.random.default_rng(7)
    K, D = 5, 4
    A = rng.normal(size=(K, D, D))
    covs = A @ np.swapaxes(A, 1, 2) + 0.2 * np.eye(D)
    model = WeightedGMM(K)
    model.weights_ = rng.dirichlet(np.ones(K))
    model.means_ = rng.normal(size=(K, D))
    model.covariances_ = covs
    ref = gmr_package.GMM(K, priors=model.weights_, means=model.means_, covariances=covs)
    for in_dims, out_dims in (([0], [1, 2, 3]), ([0, 2], [1, 3]), ([3], [1])):
        x = rng.normal(size=(2000, len(in_dims)))
        mean, cov = gmr(model, x, in_dims, out_dims)
        # The package orders outputs by index (it conditions on in_dims, returns the rest).
        full_out = [d for d in range(D) if d not in in_dims]
        pick = [full_out.index(d) for d in out_dims]
        expected = ref.predict(np.array(in_dims), x)[:, pick]
        np.testing.assert_allclose(mean, expected, atol=1e-10)
        for i in range(0, 2000, 400):
            mvn = ref.condition(np.array(in_dims), x[i]).to_mvn()
            np.testing.assert_allclose(mean[i], mvn.mean[pick], atol=1e-10)
            np.testing.assert_allclose(cov[i], mvn.covariance[np.ix_(pick, pick)], atol=1e-10)
    # the paper's approximation sum beta_k^2 sigma_k is no larger than the exact covariance here
    _, cov_paper = gmr(model, x, in_dims, out_dims, covariance="paper")
    assert np.all(cov_paper[:, 0, 0] <= cov[:, 0, 0] + 1e-12)


def test_gmr_accepts_sklearn_model_and_1d_queries():
    X = blobs()
    sk = GaussianMixture(4, random_state=0).fit(X)
    mean, cov = gmr(sk, np.linspace(0, 4, 7), [0], [1])
    assert mean.shape == (7, 1) and cov.shape == (7, 1, 1)
    assert np.all(cov > 0)


def test_collapsing_component_is_regularised():
    rng = np.random.default_rng(0)
    # 40 identical points: a component sits on them and its covariance collapses to 0.
    X = np.concatenate([np.tile([[2.0, -1.0]], (40, 1)), rng.normal(0, 1, (60, 2))])
    m = WeightedGMM(6, reg_covar=1e-6, init="kmeans", random_state=0).fit(X)
    for attr in ("weights_", "means_", "covariances_"):
        assert np.all(np.isfinite(getattr(m, attr)))
    assert np.isfinite(m.lower_bound_)
    eig = np.linalg.eigvalsh(m.covariances_)
    assert eig.min() >= 1e-6 * (1 - 1e-6)  # exactly reg_covar on the collapsed component
    assert np.all(np.isfinite(m.score_samples(X)))
    # fewer distinct points than components: still finite
    Y = np.repeat(np.array([[0.0, 0.0], [1.0, 1.0]]), 10, axis=0)
    m2 = WeightedGMM(4, init="random", random_state=1).fit(Y)
    assert np.all(np.isfinite(m2.means_)) and np.all(np.isfinite(m2.score_samples(Y)))


def test_fit_returns_self_and_attributes():
    X = blobs()
    m = WeightedGMM(4)
    assert m.fit(X) is m
    assert m.converged_ and 1 <= m.n_iter_ <= m.max_iter
    assert m.weights_.sum() == pytest.approx(1.0)
    np.testing.assert_allclose(m.predict_proba(X).sum(axis=1), 1.0)


def test_bad_input_raises():
    X = blobs(n=10)
    with pytest.raises(ValueError, match="NaN"):
        WeightedGMM(2).fit(np.where(np.arange(X.size).reshape(X.shape) == 3, np.nan, X))
    with pytest.raises(ValueError, match="fewer than n_components"):
        WeightedGMM(16).fit(X[:10])
    with pytest.raises(ValueError, match="fewer than n_components"):
        WeightedGMM(3).fit(X, sample_weight=np.r_[1.0, 1.0, np.zeros(len(X) - 2)])
    with pytest.raises(ValueError, match=">= 0"):
        WeightedGMM(2).fit(X, sample_weight=-np.ones(len(X)))
    with pytest.raises(ValueError, match="NaN"):
        WeightedGMM(2).fit(X, sample_weight=np.full(len(X), np.nan))
    with pytest.raises(ValueError, match="all zero"):
        WeightedGMM(2).fit(X, sample_weight=np.zeros(len(X)))
    with pytest.raises(ValueError, match="entries"):
        WeightedGMM(2).fit(X, sample_weight=np.ones(3))
    with pytest.raises(ValueError, match="dimension"):
        WeightedGMM(2).fit(np.ones(10))
    with pytest.raises(ValueError, match="at least 1"):
        WeightedGMM(2).fit(np.empty((0, 2)))
    with pytest.raises(ValueError, match="n_components"):
        WeightedGMM(0).fit(X)
    with pytest.raises(ValueError, match="init"):
        WeightedGMM(2, init="bogus").fit(X)
    with pytest.raises(ValueError, match="not fitted"):
        WeightedGMM(2).score_samples(X)
    m = WeightedGMM(2).fit(X)
    with pytest.raises(ValueError, match="features"):
        m.predict_proba(np.ones((3, 3)))
    with pytest.raises(ValueError, match="disjoint"):
        gmr(m, [0.0], [0], [0])
    with pytest.raises(ValueError, match="in_dims"):
        gmr(m, [0.0], [5], [1])
    with pytest.raises(ValueError, match="columns"):
        gmr(m, np.ones((3, 2)), [0], [1])


# -- scikit-learn conventions ---------------------------------------------------------------------

#: Checks of ``check_estimator`` that cannot apply, with why (see the WeightedGMM docstring).
EXPECTED_FAILED_CHECKS = {
    "check_sample_weight_equivalence_on_dense_data": (
        "the initialisations are not weight-equivalent (k-means and random responsibilities draw "
        "per row, a time slice can split repeated rows) and EM stops at tol; from a common start the "
        "EM is exact (test_integer_weights_equal_duplicated_rows)"
    ),
}


@pytest.mark.parametrize("init", ["kmeans", "quantile", "random"])
def test_passes_sklearn_check_estimator(init):
    from sklearn.utils.estimator_checks import check_estimator

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        results = check_estimator(
            WeightedGMM(n_components=2, init=init),
            on_fail=None,
            expected_failed_checks=EXPECTED_FAILED_CHECKS,
        )
    failed = {r["check_name"]: repr(r["exception"]) for r in results if r["status"] == "failed"}
    assert not failed
    assert sum(r["status"] == "passed" for r in results) >= 40


def test_clone_params_repr_and_not_fitted():
    from sklearn.base import clone
    from sklearn.exceptions import NotFittedError

    m = WeightedGMM(5, reg_covar=1e-4, init="quantile", random_state=3)
    assert m.get_params()["n_components"] == 5
    assert repr(m) == "WeightedGMM(init='quantile', n_components=5, random_state=3, reg_covar=0.0001)"
    c = clone(m)
    assert c is not m and c.get_params() == m.get_params()
    assert c.set_params(n_components=3) is c and c.n_components == 3
    with pytest.raises(NotFittedError):
        m.predict(blobs(n=10))
    m.fit(blobs(n=20))
    assert not hasattr(clone(m), "means_")
    assert m.n_features_in_ == 2


def test_fit_does_not_overwrite_its_parameters():
    m = WeightedGMM(np.int64(3), reg_covar=0, tol=np.float32(1e-3))
    m.fit(blobs(n=20))
    assert type(m.n_components) is np.int64 and m.reg_covar == 0 and type(m.tol) is np.float32
    bad = WeightedGMM(n_components="3")  # the constructor stores; fit validates and names it
    assert bad.n_components == "3"
    with pytest.raises(TypeError, match="n_components"):
        bad.fit(blobs(n=20))


@pytest.mark.parametrize("init", ["quantile", "kmeans"])
def test_weight_scale_invariance(init):
    # Only the relative weights matter: the guard on N_k is relative to the mean weight.
    X = blobs(seed=3, n=80)
    w = np.random.default_rng(0).uniform(0.1, 1.0, len(X))
    ref = WeightedGMM(6, init=init, tol=1e-10, max_iter=500).fit(X, sample_weight=w)
    for scale in (1e-20, 1e-10, 1e-3, 1e3, 1e10, 1e20):
        m = WeightedGMM(6, init=init, tol=1e-10, max_iter=500).fit(X, sample_weight=w * scale)
        np.testing.assert_allclose(m.weights_, ref.weights_, rtol=1e-7, atol=1e-12)
        np.testing.assert_allclose(m.means_, ref.means_, rtol=1e-7, atol=1e-10)
        np.testing.assert_allclose(m.covariances_, ref.covariances_, rtol=1e-7, atol=1e-10)
        assert m.score(X, sample_weight=w * scale) == pytest.approx(ref.score(X, sample_weight=w))


# -- the vectorised EM against a plain per-component reference ------------------------------------


def reference_em(X, w, init, *, reg_covar, max_iter, tol):
    """Weighted-likelihood EM written the straightforward way: one component at a time, log N from
    each covariance's Cholesky factor, logsumexp over components.  ``init`` is "quantile" (time
    slices of equal weight along the first feature) or a dict of initial parameters."""
    from scipy.linalg import solve_triangular
    from scipy.special import logsumexp

    n, d = X.shape
    guard = 10 * np.finfo(float).eps * w.mean()

    def m_step(resp):
        K = resp.shape[1]
        nk, means, covs = np.empty(K), np.empty((K, d)), np.empty((K, d, d))
        for k in range(K):
            r = resp[:, k] * w
            nk[k] = r.sum() + guard
            means[k] = r @ X / nk[k]
            diff = X - means[k]
            covs[k] = (r[:, None] * diff).T @ diff / nk[k] + reg_covar * np.eye(d)
        return nk / nk.sum(), means, covs

    def e_step(weights, means, covs):
        log_prob = np.empty((n, len(weights)))
        for k in range(len(weights)):
            chol = np.linalg.cholesky(covs[k])
            z = solve_triangular(chol, (X - means[k]).T, lower=True, check_finite=False)
            log_det = np.log(np.diag(chol)).sum()
            log_prob[:, k] = np.log(weights[k]) - 0.5 * (d * np.log(2 * np.pi) + (z**2).sum(axis=0)) - log_det
        log_norm = logsumexp(log_prob, axis=1)
        return np.dot(w, log_norm) / w.sum(), np.exp(log_prob - log_norm[:, None])

    if isinstance(init, dict):
        params = (init["weights"] / init["weights"].sum(), init["means"], init["covariances"])
    else:
        K = init[1]
        order = np.argsort(X[:, 0], kind="stable")
        labels = np.clip((np.cumsum(w[order]) / w.sum() * K - 1e-12).astype(int), 0, K - 1)
        resp = np.zeros((n, K))
        resp[order, labels] = 1.0
        params = m_step(resp)
    lower_bound, converged = -np.inf, False
    for n_iter in range(1, max_iter + 1):  # noqa: B007
        prev = lower_bound
        lower_bound, resp = e_step(*params)
        params = m_step(resp)
        if abs(lower_bound - prev) < tol:
            converged = True
            break
    return params, n_iter, converged, lower_bound


def clustered(d, seed, n_per=150, spacing=6.0):
    """Four anisotropic clusters in d dimensions; ``spacing`` (in standard deviations) 40 leaves most
    responsibilities below exp(-600), the E-step's negligible threshold."""
    rng = np.random.default_rng(seed)
    centres = rng.uniform(-1, 1, (4, d)) * spacing
    scales = rng.uniform(0.3, 1.5, (4, d))
    return np.concatenate([rng.normal(c, s, (n_per, d)) for c, s in zip(centres, scales, strict=True)])


def assert_matches_reference(model, ref, rtol=1e-10):
    (weights, means, covs), n_iter, converged, lower_bound = ref
    assert model.n_iter_ == n_iter and model.converged_ == converged
    for ours, theirs in ((model.weights_, weights), (model.means_, means), (model.covariances_, covs)):
        assert np.max(np.abs(ours - theirs)) <= rtol * np.max(np.abs(theirs))
    assert abs(model.lower_bound_ - lower_bound) <= rtol * abs(lower_bound)
    expected_prec = np.swapaxes(np.linalg.inv(np.linalg.cholesky(covs)), -1, -2)
    np.testing.assert_allclose(model.precisions_cholesky_, expected_prec, rtol=1e-8, atol=1e-10)


@pytest.mark.parametrize("weighted", [False, True])
@pytest.mark.parametrize("K", [1, 4, 16])
@pytest.mark.parametrize("d", [1, 2, 3, 5])
def test_em_equals_per_component_reference(d, K, weighted):
    X = clustered(d, seed=10 * d + K)
    w = np.random.default_rng(K).uniform(0.1, 1.0, len(X)) if weighted else np.ones(len(X))
    kwargs = dict(reg_covar=1e-6, max_iter=150, tol=1e-7)
    model = WeightedGMM(K, init="quantile", **kwargs).fit(X, sample_weight=w if weighted else None)
    assert_matches_reference(model, reference_em(X, w, ("quantile", K), **kwargs))
    init = initial_params(X, K, seed=d)
    model = WeightedGMM(K, init=init, **kwargs).fit(X, sample_weight=w)
    assert_matches_reference(model, reference_em(X, w, init, **kwargs))


@pytest.mark.parametrize("d", [1, 2, 3, 5])
def test_em_equals_reference_when_responsibilities_underflow(d):
    # Clusters 40 standard deviations apart: most log-responsibilities are below -600 (set to 0
    # by the fast E-step, left to exp's underflow by the reference).
    X = clustered(d, seed=d, spacing=40.0)
    w = np.random.default_rng(d).uniform(0.2, 0.9, len(X))
    kwargs = dict(reg_covar=1e-6, max_iter=200, tol=1e-8)
    model = WeightedGMM(8, init="quantile", **kwargs).fit(X, sample_weight=w)
    ref = reference_em(X, w, ("quantile", 8), **kwargs)
    assert_matches_reference(model, ref)


def test_em_equals_reference_on_time_sliced_demonstrations():
    # The shape of paper 1's fits: {s, f} rows of six weighted demonstrations, 16 components.
    s = np.tile(np.exp(-np.linspace(0, 1, 500)), 6)
    rng = np.random.default_rng(3)
    f = np.sin(8 * s) * 1e3 + rng.normal(0, 50, s.size) + np.repeat(np.arange(6) * 20.0, 500)
    X = np.column_stack([s, f])
    w = np.repeat(PAPER_WEIGHTS, 500)
    kwargs = dict(reg_covar=1e-6, max_iter=300, tol=1e-5)
    model = WeightedGMM(16, init="quantile", **kwargs).fit(X, sample_weight=w)
    assert model.n_iter_ > 10
    assert_matches_reference(model, reference_em(X, w, ("quantile", 16), **kwargs))


@pytest.mark.parametrize("d", [1, 2, 5])
def test_precision_cholesky(d):
    from repro.mixture import _precision_cholesky

    rng = np.random.default_rng(d)
    A = rng.normal(size=(16, d, d))
    covs = A @ np.swapaxes(A, 1, 2) + 1e-3 * np.eye(d)
    P = _precision_cholesky(covs)
    np.testing.assert_allclose(np.tril(P, -1), 0.0, atol=1e-12 * np.abs(P).max())
    np.testing.assert_allclose(
        P @ np.swapaxes(P, 1, 2) @ covs, np.broadcast_to(np.eye(d), covs.shape), atol=1e-8
    )
    covs[3] = -np.eye(d)
    with pytest.raises(ValueError, match="positive definite"):
        _precision_cholesky(covs)
