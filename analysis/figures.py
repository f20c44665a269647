"""Figures from plane-shear runs: mu*(I) per eta with the fitted law (paper, Fig. 2a), and nu(I).

    python3 -m analysis.figures runs/shear figures/    writes shear_law.png and shear_law.pdf
"""
import sys
from pathlib import Path

import matplotlib

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from analysis.law import fit_linear, load_summaries, points  # noqa: E402


def shear_law_figure(summaries, out_dir):
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    fig, (ax_mu, ax_nu) = plt.subplots(1, 2, figsize=(9, 3.8))
    for (eta, (I, mu, err)), (_, (_, nu, nerr)) in zip(points(summaries, 'mu_star').items(), points(summaries, 'nu').items()):
        line = ax_mu.errorbar(I, mu, yerr=err, fmt='o', capsize=2, label=f'η = {eta:g}')
        ax_nu.errorbar(I, nu, yerr=nerr, fmt='o', capsize=2, color=line[0].get_color(), label=f'η = {eta:g}')
        if len(I) >= 2:
            f = fit_linear(I, mu, err)
            x = np.linspace(0, I.max() * 1.05, 50)
            ax_mu.plot(x, f['intercept'] + f['slope'] * x, '-', color=line[0].get_color(), lw=1)
    ax_mu.set_xlabel('inertial number I = γ̇ √(m/P)')
    ax_mu.set_ylabel('effective friction μ* = τ/P')
    ax_nu.set_xlabel('inertial number I')
    ax_nu.set_ylabel('solid fraction ν')
    for ax in (ax_mu, ax_nu):
        ax.set_xlim(left=0)
        ax.legend(fontsize=8)
    fig.tight_layout()
    for ext in ('png', 'pdf'):
        fig.savefig(out_dir / f'shear_law.{ext}', dpi=150)
    plt.close(fig)
    return out_dir / 'shear_law.png'


if __name__ == '__main__':
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    print(shear_law_figure(load_summaries(sys.argv[1]), sys.argv[2]))
