"""parallel.my_cases: blocks of consecutive cases or sharing keys, each case on exactly one rank (the
ranks are simulated: no MPI needed)."""

import pytest

from quadrotor_eap.app import parallel
from quadrotor_eap.app.grid import grid_cases, grid_sharing
from quadrotor_eap.config import Config


def _split(monkeypatch, n, group, size):
    parts = []
    for r in range(size):
        monkeypatch.setattr(parallel, "rank_size", lambda r=r: (r, size))
        parts.append(parallel.my_cases(n, group))
    return parts


def test_blocks_and_keys_put_every_case_on_one_rank(monkeypatch):
    assert _split(monkeypatch, 7, 2, 2) == [[0, 1, 4, 5], [2, 3, 6]]
    keys = ["a", "b", "a", "c", "b", "a"]
    assert _split(monkeypatch, 6, keys, 2) == [[0, 2, 3, 5], [1, 4]]  # a, c on rank 0; b on rank 1
    assert _split(monkeypatch, 6, keys, 1) == [list(range(6))]
    with pytest.raises(ValueError, match="5 keys for 6 cases"):
        parallel.my_cases(6, keys[:5])


def test_grid_keys_keep_the_shared_sub_problems_on_one_rank(monkeypatch):
    cases = grid_cases(Config())
    keys = grid_sharing(cases)
    assert len(set(keys)) == 15  # 3 ISA offsets x 5 power scales
    parts = _split(monkeypatch, len(cases), keys, 2)
    assert sorted(parts[0] + parts[1]) == list(range(len(cases)))
    for part in parts:  # a key's cases (every h and specific energy) all on this rank or none
        mine = {keys[i] for i in part}
        assert sum(1 for k in keys if k in mine) == len(part)
    assert [len(p) for p in parts] == [8 * 33, 7 * 33]
