"""Maximum-likelihood logistic regression with a random intercept per cluster.

``logit P(y_ij = 1 | u_i) = x_ij . beta + sigma * u_i``, ``u_i ~ N(0, 1)``, one
cluster (participant) i per intercept. The marginal likelihood of a cluster,
``L_i = integral of prod_j p(y_ij | u) phi(u) du``, has no closed form; it is
computed by adaptive Gauss-Hermite quadrature (Liu & Pierce 1994; Pinheiro &
Bates 1995): the integrand's mode and curvature are found per cluster by Newton
steps, and ``nodes`` Gauss-Hermite points are centred and scaled on them, which
is exact for a Gaussian integrand and accurate to many digits here with 15
points (the tests check it against ``scipy.integrate.quad``). The log
likelihood is maximised over ``(beta, log sigma)`` by BFGS; standard errors come
from the inverse of the numerical Hessian at the maximum (Wald intervals).

No well-kept Python library fits this model by maximum likelihood (statsmodels
has only the variational-Bayes ``BinomialBayesMixedGLM``), so it is written here,
small, and tested against reference computations.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy.optimize import minimize
from scipy.special import expit, log_expit

#: What the optimiser minimises: parameters -> the negative log-likelihood.
_Objective = Callable[[np.ndarray], float]

NODES = 15
_NEWTON_STEPS = 10


@dataclass(frozen=True)
class Clustered:
    """Outcomes collapsed to cells: distinct design rows ``x`` within each cluster, with
    ``hits`` of ``n`` trials; rows sorted by cluster, ``starts`` where each cluster begins.

    The Bernoulli likelihood of a cell's trials is ``p**hits * (1 - p)**(n - hits)``
    exactly, so collapsing changes nothing but the cost.
    """

    x: np.ndarray
    hits: np.ndarray
    n: np.ndarray
    starts: np.ndarray
    cluster: np.ndarray

    @classmethod
    def build(cls, x: np.ndarray, y: np.ndarray, groups: np.ndarray) -> Clustered:
        """Collapse trials with the same cluster (any labels) and design row."""
        codes = np.unique(np.asarray(groups), return_inverse=True)[1].astype(float)
        x = np.asarray(x, float)
        keys, cell = np.unique(np.column_stack([codes, x]), axis=0, return_inverse=True)
        cell = cell.ravel()
        hits = np.bincount(cell, weights=np.asarray(y, float), minlength=len(keys))
        n = np.bincount(cell, minlength=len(keys)).astype(float)
        cluster = keys[:, 0].astype(np.int64)
        starts = np.flatnonzero(np.r_[True, cluster[1:] != cluster[:-1]])
        return cls(keys[:, 1:], hits, n, starts, cluster)


@dataclass(frozen=True)
class GlmmFit:
    """The maximum-likelihood fit: fixed effects, their SEs, sigma and diagnostics."""

    beta: np.ndarray
    se: np.ndarray
    sigma: float
    se_log_sigma: float
    loglik: float
    converged: bool
    message: str


def _cluster_sum(values: np.ndarray, data: Clustered) -> np.ndarray:
    return np.add.reduceat(values, data.starts, axis=0)


def _modes(eta: np.ndarray, sigma: float, data: Clustered) -> tuple[np.ndarray, np.ndarray]:
    """Per cluster: the mode of log p(y | u) + log phi(u) in u, and the curvature there."""
    u = np.zeros(len(data.starts))
    for _ in range(_NEWTON_STEPS):
        p = expit(eta + sigma * u[data.cluster])
        grad = sigma * _cluster_sum(data.hits - data.n * p, data) - u
        curv = sigma**2 * _cluster_sum(data.n * p * (1.0 - p), data) + 1.0
        u = u + grad / curv
    p = expit(eta + sigma * u[data.cluster])
    return u, sigma**2 * _cluster_sum(data.n * p * (1.0 - p), data) + 1.0


@lru_cache(maxsize=8)
def _rule(nodes: int) -> tuple[np.ndarray, np.ndarray]:
    z, w = np.polynomial.hermite.hermgauss(nodes)
    z.flags.writeable = w.flags.writeable = False
    return z, w


def cluster_loglik(
    beta: np.ndarray, sigma: float, data: Clustered, nodes: int = NODES
) -> np.ndarray:
    """The marginal log likelihood of each cluster (adaptive Gauss-Hermite)."""
    eta = data.x @ beta
    mode, curv = _modes(eta, sigma, data)
    z, w = _rule(nodes)
    scale = np.sqrt(2.0 / curv)  # sqrt(2) * posterior SD
    u = mode[:, None] + scale[:, None] * z[None, :]  # (clusters, nodes)
    lin = eta[:, None] + sigma * u[data.cluster]
    obs = data.hits[:, None] * log_expit(lin) + (data.n - data.hits)[:, None] * log_expit(-lin)
    h = _cluster_sum(obs, data) - 0.5 * u**2 - 0.5 * np.log(2.0 * np.pi) + z[None, :] ** 2
    top = h.max(axis=1, keepdims=True)
    return np.log(scale) + top[:, 0] + np.log(np.exp(h - top) @ w)


LOG_SD_RANGE = (-12.0, 5.0)  # SD from 6e-6 (the boundary, 0) to 148 (no longer a logit scale)


def _negloglik(theta: np.ndarray, data: Clustered, nodes: int) -> float:
    """Minus the log likelihood; log SD is held inside LOG_SD_RANGE (line searches of the
    optimiser may try any value, and exp() must neither overflow nor lose the boundary)."""
    log_sd = float(np.clip(theta[-1], *LOG_SD_RANGE))
    value = -float(cluster_loglik(theta[:-1], float(np.exp(log_sd)), data, nodes).sum())
    return value if np.isfinite(value) else 1e300


def _hessian(f: _Objective, theta: np.ndarray, step: float = 1e-4) -> np.ndarray:
    """Central-difference Hessian of ``f`` at ``theta``."""
    k = len(theta)
    h = np.zeros((k, k))
    eye = np.eye(k) * step
    for i in range(k):
        for j in range(i, k):
            h[i, j] = h[j, i] = (
                f(theta + eye[i] + eye[j])
                - f(theta + eye[i] - eye[j])
                - f(theta - eye[i] + eye[j])
                + f(theta - eye[i] - eye[j])
            ) / (4.0 * step**2)
    return h


def _start(data: Clustered) -> np.ndarray:
    """Ordinary logistic regression by a few Newton steps, and log sigma = log 1."""
    beta = np.zeros(data.x.shape[1])
    for _ in range(25):
        p = expit(data.x @ beta)
        hess = data.x.T @ (data.x * (data.n * p * (1 - p))[:, None]) + 1e-8 * np.eye(len(beta))
        beta = beta + np.linalg.solve(hess, data.x.T @ (data.hits - data.n * p))
    return np.r_[np.clip(beta, -8, 8), 0.0]


def _gradient(f: _Objective, theta: np.ndarray, step: float = 1e-5) -> np.ndarray:
    eye = np.eye(len(theta)) * step
    return np.array([(f(theta + e) - f(theta - e)) / (2.0 * step) for e in eye])


def _polish(
    f: _Objective, theta: np.ndarray, steps: int = 2
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Newton steps on central differences from the optimiser's end; (theta, grad, hess)."""
    for _ in range(steps):
        grad, hess = _gradient(f, theta), _hessian(f, theta)
        if np.abs(grad).max() < 1e-5:
            return theta, grad, hess
        try:
            move = np.linalg.solve(hess, grad)
        except np.linalg.LinAlgError:
            break
        if not np.all(np.isfinite(move)) or f(theta - move) > f(theta):
            break
        theta = theta - move
    return theta, _gradient(f, theta), _hessian(f, theta)


def fit_glmm(x: np.ndarray, y: np.ndarray, groups: np.ndarray, nodes: int = NODES) -> GlmmFit:
    """Fit ``y ~ x + (1 | groups)`` by maximum likelihood.

    Parameters
    ----------
    x : numpy.ndarray
        Fixed-effects design (n, p), intercept column included.
    y : numpy.ndarray
        0/1 outcomes (n,).
    groups : numpy.ndarray
        Cluster labels (n,).
    nodes : int
        Gauss-Hermite points per cluster.

    Returns
    -------
    GlmmFit
        ``converged`` is False when the gradient at the end (central differences) is
        above 1e-3 or the Hessian is not positive definite; ``message`` says which. BFGS
        is followed by up to two Newton steps on the numerical gradient and Hessian.
    """
    data = Clustered.build(x, y, groups)

    def f(t: np.ndarray) -> float:
        return _negloglik(t, data, nodes)

    res = minimize(f, _start(data), method="BFGS", options={"gtol": 1e-6, "maxiter": 500})
    theta, grad, hess = _polish(f, res.x)
    problems = []
    if not np.all(np.isfinite(grad)) or np.abs(grad).max() > 1e-3:
        problems.append(f"gradient {np.abs(grad).max():.1e} at the end ({res.message})")
    eig = np.linalg.eigvalsh(hess) if np.all(np.isfinite(hess)) else np.array([np.nan])
    if not np.all(eig > 0):
        cov = np.full_like(hess, np.nan)
        problems.append("the Hessian is not positive definite")
    else:
        cov = np.linalg.inv(hess)
    if theta[-1] >= LOG_SD_RANGE[1]:
        problems.append("the participant SD ran off to infinity (complete separation?)")
    se = np.sqrt(np.clip(np.diag(cov), 0.0, None))
    sd = float(np.exp(np.clip(theta[-1], *LOG_SD_RANGE)))
    return GlmmFit(
        theta[:-1],
        se[:-1],
        sd,
        float(se[-1]),
        -f(theta),
        not problems,
        "; ".join(problems) or "converged",
    )
