"""Numbers as users write them, and state files checked before YADE reads them (no YADE needed)."""
import gzip
import sys

import pytest

from conftest import REPO

sys.path.insert(0, str(REPO / 'yade_scripts'))
from scene_params import number  # noqa: E402

from common.run_io import state_bytes, verify_state  # noqa: E402


@pytest.mark.parametrize('text, value', [('1e4', 1e4), ('1/50', 0.02), ('10**4', 1e4), ('2*pi', 6.283185307179586),
                                         ('(1+2)*3', 9.0), (' 5 ', 5.0), ('-3', -3.0)])
def test_numbers_and_the_arithmetic_of_batch_tables_are_read(text, value):
    assert number(text) == pytest.approx(value, rel=1e-15)


@pytest.mark.parametrize('text', ['10^4', 'abs(2)', '__import__("os").getcwd()', '1/0', '2**10000', 'x', 'True', '0.1.2'])
def test_a_caret_a_name_or_a_call_is_not_a_number(text):
    assert number(text) is None  # 10^4 is XOR in Python: 14, which once ran as kappa


def test_a_state_written_by_the_project_verifies_and_any_flipped_byte_or_cut_is_found(tmp_path):
    payload = bytes(range(256)) * 400
    good = tmp_path / 'state.yade.gz'
    good.write_bytes(state_bytes(payload))
    assert verify_state(good) is None and gzip.decompress(good.read_bytes()) == payload
    raw = good.read_bytes()
    bad = tmp_path / 'bad.yade.gz'
    # a flip anywhere that carries data: magic, method, flags, digest, the stream, CRC, length (not the header's
    # time, extra flags and OS bytes 4-9, which no reader uses: a flip there leaves a good state)
    for at in [a for a in range(0, len(raw), max(1, len(raw) // 97)) if not 4 <= a <= 9] + [len(raw) - 5, len(raw) - 1]:
        flipped = bytearray(raw)
        flipped[at] ^= 0x10
        bad.write_bytes(bytes(flipped))
        assert verify_state(bad) is not None, at
    for cut in (0, 1, 10, len(raw) // 2, len(raw) - 1):
        bad.write_bytes(raw[:cut])
        assert verify_state(bad) is not None, cut


def test_a_state_saved_by_yades_own_gzip_has_no_digest_and_verifies_by_its_crc(tmp_path):
    old = tmp_path / 'old.yade.gz'
    old.write_bytes(gzip.compress(b'archive' * 1000))
    assert verify_state(old) is None
