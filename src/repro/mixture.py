"""Fatigue-weighted Gaussian mixture model (W-GMM) and Gaussian mixture regression, paper 1 Eq. (6)-(13).

**Where we differ from the paper.**  Eq. (9) multiplies numerator and denominator of the
responsibility by the same MF_j, so the weight cancels, and Eq. (10) then divides by N: read
literally the fatigue factors change nothing (the means agree to 1e-14 whatever the weights).  We
implement *weighted-likelihood EM*, which maximises ``sum_j w_j log p(x_j)``: the E-step is the
ordinary one (computed with log-sum-exp), the weights enter the M-step::

    N_k = sum_j w_j g_jk,   alpha_k = N_k / sum_j w_j,   mu_k = sum_j w_j g_jk x_j / N_k,
    Sigma_k = sum_j w_j g_jk (x_j - mu_k)(x_j - mu_k)^T / N_k + reg_covar * I.

With equal weights this is exactly scikit-learn's ``GaussianMixture`` (full covariances); integer
weights equal duplicated rows and zero weights equal removed rows.  ``lower_bound_`` is the
weighted mean log-likelihood ``sum_j w_j log p(x_j) / sum_j w_j`` of the parameters *before* the last
M-step, as in scikit-learn.  The EM works on (K, n) arrays (components along the first axis) and sets
responsibilities below ``exp(-600)`` times a sample's largest one to 0 (exp would underflow to 0 or a
subnormal there, slowly); the tests check it against a per-component reference EM to 1e-10.

:func:`gmr` conditions the fitted mixture on input dimensions, Eq. (11)-(13), vectorised over queries.
"""

from __future__ import annotations

import numpy as np
from scipy import sparse
from scipy.special import logsumexp
from sklearn.base import BaseEstimator, DensityMixin
from sklearn.cluster import KMeans
from sklearn.utils.validation import check_is_fitted

from repro import limits
from repro._checks import as_float_array, as_index_vector, as_int, as_positive_float
from repro._constraints import (
    SEED,
    Array,
    HasAttributes,
    Ignored,
    Instance,
    Interval,
    Options,
    check_value,
    declare_params,
    validate_params,
)

_MODEL = HasAttributes(
    "weights_", "means_", "covariances_", what="a fitted mixture", example=lambda: _example_model()
)
_DIMS = [Interval(int, 0, limits.MAX_CHANNELS), Instance(list, tuple, np.ndarray, example=lambda: [0])]

__all__ = ["WeightedGMM", "gmr", "literal_responsibilities"]

_INITS = ("kmeans", "quantile", "random")
_LOG_2PI = np.log(2.0 * np.pi)
#: E-step responsibilities below ``exp(_LOG_NEGLIGIBLE)`` ~ 3e-261 times the largest one (which is
#: 1 after the shift) are set to 0 instead of being left to exp's underflow: they are far below
#: the round-off of every sum they enter, and exp (and later arithmetic) is several times slower
#: on arguments that underflow to subnormals or 0 -- a quarter of them on time-sliced {s, f} data.
_LOG_NEGLIGIBLE = -600.0


def _precision_cholesky(covariances: np.ndarray) -> np.ndarray:
    """Upper-triangular ``P_k`` with ``P_k P_k^T = Sigma_k^{-1}`` (scikit-learn's convention)."""
    try:
        chol = np.linalg.cholesky(covariances)
    except np.linalg.LinAlgError:
        raise ValueError("a covariance matrix is not positive definite; increase reg_covar") from None
    d = covariances.shape[-1]
    eye = np.broadcast_to(np.eye(d), covariances.shape)
    inv_lower = np.linalg.solve(chol, eye)  # L^{-1}
    return np.swapaxes(inv_lower, -1, -2)


def _with_ones(X: np.ndarray) -> np.ndarray:
    """(d + 1, n) transposed data with a last row of ones, the layout of the EM's products."""
    Xt1 = np.empty((X.shape[1] + 1, X.shape[0]))
    Xt1[:-1] = X.T
    Xt1[-1] = 1.0
    return Xt1


def _log_joint(Xt1: np.ndarray, means: np.ndarray, prec_chol: np.ndarray, log_weights) -> np.ndarray:
    """(K, n) ``log alpha_k + log N(x_j; mu_k, Sigma_k)`` from the precision Cholesky factors.

    ``Xt1`` is the (d + 1, n) output of :func:`_with_ones`.  Components lie along the first axis so
    that the reductions over them (log-sum-exp, M-step sums) run over contiguous rows: reducing the
    short trailing axis of an (n, K) array is several times slower.
    """
    d, n = Xt1.shape[0] - 1, Xt1.shape[1]
    K = means.shape[0]
    log_det = np.log(np.diagonal(prec_chol, axis1=1, axis2=2)).sum(axis=1)  # = -1/2 log|Sigma|
    # Row e K + k holds column e of P_k and -mu_k^T P_k[:, e]: y = (x - mu_k)^T P_k in one
    # (K d, d + 1) x (d + 1, n) product instead of K small ones and a subtraction.
    P = np.empty((d, K, d + 1))
    P[:, :, :d] = np.transpose(prec_chol, (2, 0, 1))
    P[:, :, d] = -np.einsum("kd,kde->ek", means, prec_chol)
    y = P.reshape(d * K, d + 1) @ Xt1
    y *= y
    y = y.reshape(d, K, n)
    maha = y[0]
    for e in range(1, d):
        maha += y[e]
    maha *= -0.5
    maha += (log_det + log_weights - 0.5 * d * _LOG_2PI)[:, None]
    return maha


def _log_gaussian(X: np.ndarray, means: np.ndarray, prec_chol: np.ndarray) -> np.ndarray:
    """(n, K) log N(x_j; mu_k, Sigma_k) from the precision Cholesky factors."""
    log_prob = _log_joint(_with_ones(X), means, prec_chol, np.zeros(means.shape[0]))
    return np.ascontiguousarray(log_prob.T)


def _power_of_two_scaled(w: np.ndarray) -> np.ndarray:
    """``w`` scaled by a power of two so that its largest entry lies in [0.5, 1): exact (no
    rounding), and sums of huge or tiny weights stay finite and normal."""
    return np.ldexp(w, -int(np.frexp(w.max())[1]))


class WeightedGMM(DensityMixin, BaseEstimator):
    """Gaussian mixture with per-sample weights fitted by weighted-likelihood EM (paper 1 Eq. 6-10).

    A scikit-learn estimator (``clone``, ``get_params``/``set_params``, ``check_is_fitted``): the
    constructor only stores its parameters, :meth:`fit` validates them into local variables and
    sets the fitted attributes, which end in ``_``.

    Parameters
    ----------
    n_components : int, default 16
        Number of Gaussian components K (paper 1: 16).
    reg_covar : float, default 1e-6
        Added to the diagonal of every covariance in the M-step (keeps a collapsing component
        positive definite), in the squared units of ``X``.
    max_iter : int, default 200
        Maximum number of EM iterations.
    tol : float, default 1e-4
        Convergence threshold on the change of the weighted mean log-likelihood.
    init : {"kmeans", "quantile", "random"} or dict, default "kmeans"
        "kmeans" (weighted k-means labels, as scikit-learn's default), "quantile" (K slices of equal
        total weight along the first feature -- for ``{s, f}`` data, time slices), "random" (random
        responsibilities), or a dict with "weights", "means", "covariances" giving the initial
        parameters.
    random_state : int, default 0
        Seed of the ``numpy.random.Generator`` used by "kmeans" and "random".

    Attributes
    ----------
    weights_ : ndarray, shape (K,)
        Priors alpha_k.
    means_ : ndarray, shape (K, D)
        Component means.
    covariances_ : ndarray, shape (K, D, D)
        Component covariances.
    precisions_cholesky_ : ndarray, shape (K, D, D)
        Cholesky factors of the precisions.
    converged_ : bool
        Whether EM met ``tol`` within ``max_iter``.
    n_iter_ : int
        EM iterations run.
    lower_bound_ : float
        Weighted mean log-likelihood of the training data at the end.
    n_features_in_ : int
        Number of features D seen in :meth:`fit`.

    The fit depends only on the *relative* sample weights: ``sample_weight * c`` gives the same
    model for every ``c > 0`` (the guard that keeps an empty component finite is relative to the
    mean weight).  It passes scikit-learn's ``check_estimator`` (tested with ``n_components=2``:
    the checks' data sets are smaller than the default 16 components) except one check that
    cannot apply: ``check_sample_weight_equivalence_on_dense_data`` compares a fit with integer
    weights to a fit on repeated rows, but the initialisations are not weight-equivalent (k-means and
    random responsibilities draw per row; a time slice can split repeated rows where it keeps the
    weighted row whole) and EM stops at ``tol``, so fits from the two starts differ by more than
    the check's 1e-7.  From a common start the EM itself is exact (weights equal repeated rows and
    zero weights removed rows, see the tests).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.mixture import WeightedGMM
    >>> rng = np.random.default_rng(0)
    >>> X = np.vstack([rng.normal(0.0, 0.5, (200, 2)), rng.normal(3.0, 0.5, (200, 2))])
    >>> w = np.r_[np.full(200, 1.0), np.full(200, 0.25)]  # the second cluster counts a quarter
    >>> gmm = WeightedGMM(n_components=2, random_state=0).fit(X, sample_weight=w)
    >>> print(np.round(np.sort(gmm.weights_), 2), gmm.converged_)
    [0.2 0.8] True
    >>> print(np.round(gmm.means_[np.argsort(gmm.means_[:, 0])], 1) + 0.0)  # + 0.0: no -0.
    [[0. 0.]
     [3. 3.]]
    >>> gmm.predict(np.array([[0.0, 0.0], [3.0, 3.0]])).tolist() == np.argsort(gmm.means_[:, 0]).tolist()
    True
    >>> print(f"{gmm.score(X, sample_weight=w):.3f}")
    -1.941
    """

    #: Declared constraints of the constructor's parameters, checked by :meth:`fit` (scikit-learn's
    #: convention: the constructor stores them unchanged).
    _parameter_constraints = {
        "n_components": [Interval(int, 1, limits.MAX_COMPONENTS)],
        "reg_covar": [Interval(float, 0.0, 1e3)],
        "max_iter": [Interval(int, 1, limits.MAX_ITERATIONS)],
        "tol": [Interval(float, 0.0, 1.0)],
        "init": [Options(_INITS), Instance(dict)],
        "random_state": [SEED, None],
    }

    def __init__(
        self,
        n_components: int = 16,
        reg_covar: float = 1e-6,
        max_iter: int = 200,
        tol: float = 1e-4,
        init="kmeans",
        random_state: int | None = 0,
    ):
        self.n_components = n_components
        self.reg_covar = reg_covar
        self.max_iter = max_iter
        self.tol = tol
        self.init = init
        self.random_state = random_state

    # -- validation ----------------------------------------------------------------------------
    def _checked_params(self) -> dict:
        """The constructor parameters, validated (never written back: ``fit`` must not change them)."""
        for name, value in self.get_params(deep=False).items():
            check_value(type(self).__name__, name, value, self._parameter_constraints[name])
        params = dict(
            n_components=as_int(self.n_components, "n_components", minimum=1),
            reg_covar=as_positive_float(self.reg_covar, "reg_covar", allow_zero=True),
            max_iter=as_int(self.max_iter, "max_iter", minimum=1),
            tol=as_positive_float(self.tol, "tol", allow_zero=True),
        )
        if isinstance(self.init, str):
            if self.init not in _INITS:
                raise ValueError(f"init must be one of {_INITS} or a dict of parameters, got {self.init!r}")
        elif not isinstance(self.init, dict):
            raise TypeError(f"init must be a string or a dict, got {type(self.init).__name__}")
        return params

    @staticmethod
    def _check_weights(sample_weight, n: int) -> np.ndarray:
        if sample_weight is None:
            return np.ones(n)
        w = as_float_array(sample_weight, "sample_weight", ndim=1)
        if w.shape[0] != n:
            raise ValueError(f"sample_weight has {w.shape[0]} entries, X has {n} samples")
        if np.any(w < 0):
            raise ValueError("sample_weight must be >= 0")
        if not w.max() > 0:
            raise ValueError("sample_weight must not be all zero")
        return w

    def _check_X(self, X, *, reset: bool) -> np.ndarray:
        if sparse.issparse(X):
            raise TypeError("X must be a dense array; WeightedGMM does not accept sparse data")
        if isinstance(X, np.ndarray) and X.size > limits.MAX_ARRAY_VALUES:  # before any copy
            raise ValueError(
                f"WeightedGMM: X has {X.size} values, more than repro.limits.MAX_ARRAY_VALUES="
                f"{limits.MAX_ARRAY_VALUES}"
            )
        if not isinstance(X, (str, bytes)) and X is not None:
            try:
                X = np.asarray(X)  # once: array-likes without numpy's array functions are accepted
            except ValueError as exc:  # ragged nested lists
                raise ValueError(f"X must be a rectangular (n_samples, n_features) array: {exc}") from None
            if X.dtype.kind == "c":
                raise ValueError("X: Complex data not supported")
        if np.ndim(X) == 1:
            raise ValueError("X must have 2 dimensions (n_samples, n_features), got 1; Reshape your data")
        X = as_float_array(X, "X", ndim=2)
        if X.shape[1] == 0:
            raise ValueError(f"X has 0 feature(s) (shape={X.shape}) while a minimum of 1 is required.")
        if reset:
            self.n_features_in_ = X.shape[1]
        elif X.shape[1] != self.n_features_in_:
            raise ValueError(
                f"X has {X.shape[1]} features, but WeightedGMM is expecting {self.n_features_in_} "
                "features as input"
            )
        return X

    def _check_init_dict(self, K: int, d: int):
        try:
            weights = as_float_array(self.init["weights"], "init['weights']", ndim=1)
            means = as_float_array(self.init["means"], "init['means']", ndim=2)
            covs = as_float_array(self.init["covariances"], "init['covariances']", ndim=3)
        except KeyError as exc:
            raise ValueError(f"init dict lacks {exc}") from None
        if weights.shape != (K,) or means.shape != (K, d) or covs.shape != (K, d, d):
            raise ValueError(f"init parameters must have shapes ({K},), ({K}, {d}), ({K}, {d}, {d})")
        return weights / weights.sum(), means.copy(), covs.copy()

    # -- EM steps ------------------------------------------------------------------------------
    @staticmethod
    def _m_step(Xt1, r, w_mean, reg_covar):
        """Weighted M-step, Eq. (10): ``Xt1`` (d + 1, n) from :func:`_with_ones`, ``r`` (K, n)
        weighted responsibilities ``w_j g_jk``, ``w_mean`` the mean sample weight."""
        sums = r @ Xt1.T  # (K, d + 1): sum_j r_jk x_j and, from the row of ones, sum_j r_jk
        d = Xt1.shape[0] - 1
        # An empty component gets a finite mean; the guard scales with the weights, so that the
        # fit does not depend on their overall scale.
        nk = sums[:, d] + 10 * np.finfo(float).eps * w_mean
        means = sums[:, :d] / nk[:, None]
        K = means.shape[0]
        # Centred per component, as scikit-learn (no cancellation far from 0), but over all
        # components at once: one (K, n) array per feature, one row-wise dot per feature pair.
        diff = np.empty((d,) + r.shape)
        for a in range(d):
            np.subtract(Xt1[a], means[:, a, None], out=diff[a])
        weighted = np.empty_like(r)
        cov = np.empty((K, d, d))
        for a in range(d):
            np.multiply(r, diff[a], out=weighted)
            for b in range(a, d):
                cov[:, a, b] = cov[:, b, a] = np.matmul(weighted[:, None, :], diff[b][:, :, None])[:, 0, 0]
        cov /= nk[:, None, None]
        cov += reg_covar * np.eye(d)
        weights = nk / nk.sum()
        return weights, means, cov

    def _e_step(self, Xt1, w):
        """E-step, Eq. (9): the weighted mean log-likelihood and the (K, n) weighted
        responsibilities ``w_j g_jk`` (the M-step's input); ``Xt1`` (d + 1, n), ``w`` (n,)."""
        log_resp = _log_joint(Xt1, self.means_, self.precisions_cholesky_, np.log(self.weights_))
        top = log_resp.max(axis=0)
        top[~np.isfinite(top)] = 0.0
        log_resp -= top
        resp = np.zeros_like(log_resp)
        negligible = np.less_equal(log_resp, _LOG_NEGLIGIBLE)
        np.exp(log_resp, out=resp, where=np.logical_not(negligible, out=negligible))
        total = resp.sum(axis=0)
        resp *= w / total
        log_norm = np.log(total)
        log_norm += top
        return float(np.dot(w, log_norm) / w.sum()), resp

    def _initial_resp(self, X, w, K, rng):
        """(K, n) initial responsibilities (components along the first axis, as in the EM)."""
        n = X.shape[0]
        if self.init == "random":
            resp = rng.uniform(size=(n, K))
            resp /= resp.sum(axis=1, keepdims=True)
            return np.ascontiguousarray(resp.T)
        resp = np.zeros((K, n))
        if self.init == "quantile":
            order = np.argsort(X[:, 0], kind="stable")
            cum = np.cumsum(w[order]) / w.sum()
            labels = np.minimum((cum * K - 1e-12).astype(int), K - 1)
            labels = np.maximum(labels, 0)
            resp[labels, order] = 1.0
            return resp
        km = KMeans(n_clusters=K, n_init=1, random_state=rng.integers(2**31 - 1))
        labels = km.fit(X, sample_weight=w).labels_
        resp[labels, np.arange(n)] = 1.0
        return resp

    def _set_fitted(self, weights, means, covariances):
        self.weights_ = weights
        self.means_ = means
        self.covariances_ = covariances
        self.precisions_cholesky_ = _precision_cholesky(covariances)

    # -- public API ----------------------------------------------------------------------------
    @declare_params({"X": Array(2), "y": Ignored(), "sample_weight": [Array(1), None]})
    def fit(self, X, y=None, sample_weight=None) -> WeightedGMM:
        """Fit the mixture by weighted-likelihood EM, Eq. (6)-(10) (weights in the M-step).

        Parameters
        ----------
        X : (n_samples, n_features) training data.
        y : ignored (scikit-learn's signature).
        sample_weight : (n_samples,) >= 0, not all zero; ``None`` means equal weights.  Only the
            relative weights matter.  At least ``n_components`` samples must carry a positive weight.
        """
        params = self._checked_params()
        K = params["n_components"]
        for attr in [a for a in vars(self) if a.endswith("_") and not a.startswith("_")]:
            delattr(self, attr)
        X = self._check_X(X, reset=True)
        w = self._check_weights(sample_weight, X.shape[0])
        n_eff = int(np.count_nonzero(w))
        if n_eff < K:
            raise ValueError(f"X has {n_eff} sample(s) with positive weight, fewer than n_components={K}")
        w = _power_of_two_scaled(w)
        w_mean, reg_covar = w.mean(), params["reg_covar"]
        Xt1 = _with_ones(X)
        if isinstance(self.init, dict):
            self._set_fitted(*self._check_init_dict(K, X.shape[1]))
        else:
            rng = np.random.default_rng(self.random_state)
            resp = self._initial_resp(X, w, K, rng)
            resp *= w
            self._set_fitted(*self._m_step(Xt1, resp, w_mean, reg_covar))
        lower_bound = -np.inf
        self.converged_ = False
        for n_iter in range(1, params["max_iter"] + 1):  # noqa: B007 (n_iter_ is read after the loop)
            prev = lower_bound
            lower_bound, resp = self._e_step(Xt1, w)
            self._set_fitted(*self._m_step(Xt1, resp, w_mean, reg_covar))
            if abs(lower_bound - prev) < params["tol"]:
                self.converged_ = True
                break
        self.n_iter_ = n_iter
        self.lower_bound_ = lower_bound
        return self

    def _log_prob(self, X) -> np.ndarray:
        check_is_fitted(self, ("means_", "covariances_", "weights_"))
        X = self._check_X(X, reset=False)
        return _log_gaussian(X, self.means_, self.precisions_cholesky_) + np.log(self.weights_)

    @declare_params({"X": Array(2)})
    def score_samples(self, X) -> np.ndarray:
        """(n,) log density ``log p(x)`` of each row of ``X`` (n, D) under the mixture, Eq. (6)."""
        return logsumexp(self._log_prob(X), axis=1)

    @declare_params({"X": Array(2), "y": Ignored(), "sample_weight": [Array(1), None]})
    def score(self, X, y=None, sample_weight=None) -> float:
        """Weighted mean log-likelihood of ``X`` (n, D); ``y`` is ignored; ``sample_weight`` (n,)."""
        log_p = self.score_samples(X)
        w = _power_of_two_scaled(self._check_weights(sample_weight, log_p.shape[0]))
        return float(np.dot(w, log_p) / w.sum())

    @declare_params({"X": Array(2)})
    def predict_proba(self, X) -> np.ndarray:
        """(n, K) responsibilities of the components for each row of ``X`` (n, D), Eq. (9)."""
        log_prob = self._log_prob(X)
        return np.exp(log_prob - logsumexp(log_prob, axis=1, keepdims=True))

    @declare_params({"X": Array(2)})
    def predict(self, X) -> np.ndarray:
        """(n,) index of the most responsible component for each row of ``X`` (n, D)."""
        return np.argmax(self.predict_proba(X), axis=1)


@validate_params(
    {
        "model": _MODEL,
        "x": Array((1, 2)),
        "in_dims": _DIMS,
        "out_dims": _DIMS,
        "covariance": Options(("total", "paper")),
    }
)
def gmr(model, x, in_dims, out_dims, *, covariance: str = "total"):
    """Gaussian mixture regression: the conditional ``p(x_out | x_in)``, Eq. (11)-(13).

    Parameters
    ----------
    model : WeightedGMM or sklearn.mixture.GaussianMixture
        Fitted mixture with ``weights_`` (K,), ``means_`` (K, D), ``covariances_`` (K, D, D) (full
        covariances).
    x : array_like, shape (n,) or (n, len(in_dims))
        Query values of the input dimensions.
    in_dims : sequence of int
        Feature indices of the inputs.
    out_dims : sequence of int
        Feature indices of the outputs (disjoint from ``in_dims``).
    covariance : {"total", "paper"}, default "total"
        "total": the exact covariance of the conditional mixture,
        ``sum_k beta_k (sigma_k + eta_k eta_k^T) - mean mean^T``; "paper": the approximation
        ``sum_k beta_k^2 sigma_k`` stated after Eq. (12).

    Returns
    -------
    (mean, covariance): (n, len(out_dims)) and (n, len(out_dims), len(out_dims)) arrays; ``mean``
    is Eq. (13).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.mixture import WeightedGMM, gmr
    >>> rng = np.random.default_rng(0)
    >>> s = rng.uniform(0.0, 1.0, 500)
    >>> X = np.column_stack([s, np.sin(2 * np.pi * s) + rng.normal(0.0, 0.05, s.size)])
    >>> gmm = WeightedGMM(n_components=8, random_state=0).fit(X)
    >>> mean, cov = gmr(gmm, np.array([0.25, 0.5, 0.75]), in_dims=[0], out_dims=[1])
    >>> mean.shape, cov.shape
    ((3, 1), (3, 1, 1))
    >>> print(np.round(mean[:, 0], 1) + 0.0)
    [ 1.  0. -1.]
    """
    for attr in ("weights_", "means_", "covariances_"):
        if not hasattr(model, attr):
            raise TypeError(f"model must be a fitted mixture with {attr}")
    weights = np.asarray(model.weights_, dtype=float)
    means = np.asarray(model.means_, dtype=float)
    covs = np.asarray(model.covariances_, dtype=float)
    if covs.ndim != 3:
        raise ValueError("model must have full covariances of shape (K, D, D)")
    D = means.shape[1]
    in_dims = as_index_vector(in_dims, "in_dims")
    out_dims = as_index_vector(out_dims, "out_dims")
    for name, dims in (("in_dims", in_dims), ("out_dims", out_dims)):
        if dims.min() < 0 or dims.max() >= D or np.unique(dims).size != dims.size:
            raise ValueError(f"{name} must hold distinct indices in 0..{D - 1}, got {dims.tolist()}")
    if np.intersect1d(in_dims, out_dims).size:
        raise ValueError("in_dims and out_dims must be disjoint")
    if covariance not in ("total", "paper"):
        raise ValueError(f"covariance must be 'total' or 'paper', got {covariance!r}")
    x = as_float_array(x, "x", ndim=(1, 2))
    if x.ndim == 1:
        x = x[:, None] if in_dims.size == 1 else x[None, :]
    if x.shape[1] != in_dims.size:
        raise ValueError(f"x has {x.shape[1]} columns, in_dims has {in_dims.size}")

    s_ii = covs[:, in_dims[:, None], in_dims[None, :]]  # (K, i, i)
    s_oi = covs[:, out_dims[:, None], in_dims[None, :]]  # (K, o, i)
    s_oo = covs[:, out_dims[:, None], out_dims[None, :]]  # (K, o, o)
    mu_i = means[:, in_dims]
    mu_o = means[:, out_dims]
    gain = np.swapaxes(np.linalg.solve(s_ii, np.swapaxes(s_oi, 1, 2)), 1, 2)  # Sigma_oi Sigma_ii^-1
    cond_cov = s_oo - gain @ np.swapaxes(s_oi, 1, 2)  # Eq. (12), sigma_k^2
    diff = x[None, :, :] - mu_i[:, None, :]  # (K, n, i)
    eta = mu_o[:, None, :] + np.einsum("koi,kni->kno", gain, diff)  # Eq. (12), eta_k
    log_beta = _log_joint(_with_ones(x), mu_i, _precision_cholesky(s_ii), np.log(weights))  # (K, n)
    beta = np.exp(log_beta - logsumexp(log_beta, axis=0))
    mean = np.einsum("kn,kno->no", beta, eta)
    if covariance == "paper":
        cov = np.einsum("kn,koq->noq", beta**2, cond_cov)
    else:
        second = np.einsum("kn,koq->noq", beta, cond_cov) + np.einsum("kn,kno,knq->noq", beta, eta, eta)
        cov = second - mean[:, :, None] * mean[:, None, :]
    return mean, cov


@validate_params({"model": _MODEL, "X": Array(2), "sample_weight": Array(1)})
def literal_responsibilities(model: WeightedGMM, X, sample_weight) -> np.ndarray:
    """(n, K) responsibilities of Eq. (9) read literally: ``MF_j alpha_k N_k(x_j)`` over
    ``sum_i MF_j alpha_i N_i(x_j)``.  The factor ``MF_j`` of sample ``j`` multiplies numerator and
    denominator alike, so this equals ``model.predict_proba(X)`` whatever the weights -- the reason
    we put the weights into the M-step instead (module docstring).

    Parameters
    ----------
    model : a fitted :class:`WeightedGMM`.
    X : (n, D) samples.
    sample_weight : (n,) fatigue factors MF_j (> 0: with MF_j = 0 Eq. 9 is 0 / 0).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.mixture import WeightedGMM, literal_responsibilities
    >>> rng = np.random.default_rng(0)
    >>> X = rng.normal(0.0, 1.0, (100, 2))
    >>> gmm = WeightedGMM(n_components=2, random_state=0).fit(X)
    >>> mf = rng.uniform(0.1, 1.0, 100)
    >>> bool(np.allclose(literal_responsibilities(gmm, X, mf), gmm.predict_proba(X)))
    True
    """
    if not isinstance(model, WeightedGMM):
        raise TypeError(f"model must be a fitted WeightedGMM, got {type(model).__name__}")
    gamma = model.predict_proba(X)
    mf = model._check_weights(sample_weight, gamma.shape[0])[:, None]
    if np.any(mf == 0):
        raise ValueError("sample_weight must be > 0: with MF_j = 0, Eq. (9) read literally is 0 / 0")
    numerator = mf * gamma
    return numerator / numerator.sum(axis=1, keepdims=True)


def _example_model() -> WeightedGMM:
    """A small fitted mixture (the common parameter test's example of a model)."""
    X = np.column_stack([np.linspace(0.0, 1.0, 60), np.sin(np.linspace(0.0, 3.0, 60))])
    return WeightedGMM(n_components=2, max_iter=5).fit(X)
