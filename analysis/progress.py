"""Progress of a campaign: runs done / total, elapsed, estimated remaining.

    python3 -m analysis.progress RESULTS SUMMARY...   (called by make after each run)
"""
import sys
import time
from pathlib import Path


def progress_line(results, summaries, now=None):
    """The line for a campaign whose runs finish as the listed summary.json files appear. The estimate
    assumes the remaining runs cost what the ones finished since the campaign started cost on average."""
    now = time.time() if now is None else now
    started_file = Path(results) / '.started'
    started = float(started_file.read_text()) if started_file.exists() else now
    done = [Path(s) for s in summaries if Path(s).exists()]
    this_campaign = [s for s in done if s.stat().st_mtime >= started]
    elapsed = now - started
    left = len(summaries) - len(done)
    line = f'campaign {results}: {len(done)}/{len(summaries)} runs done, elapsed {elapsed / 60:.1f} min'
    if this_campaign and left:
        line += f', remaining ~{elapsed / len(this_campaign) * left / 60:.0f} min (estimate)'
    return line


if __name__ == '__main__':
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    print(progress_line(sys.argv[1], sys.argv[2:]), flush=True)
