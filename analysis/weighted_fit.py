"""The parameters' covariance of a weighted least-squares fit (scipy's least_squares on residuals / errors), scaled by
chi2/dof where that exceeds 1: a form that misses its points by more than their errors has its parameters' errors
widened in proportion, never narrowed."""
import numpy as np


def scaled_covariance(res):
    """res: a least_squares result whose residuals are (model - data) / error."""
    dof = len(res.fun) - len(res.x)
    chi2 = float(res.fun @ res.fun)
    return np.linalg.pinv(res.jac.T @ res.jac) * max(1.0, chi2 / dof if dof > 0 else 1.0)
