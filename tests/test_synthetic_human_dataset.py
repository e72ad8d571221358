"""``make data``'s human dataset (repro.synthetic.human.dataset)."""

from repro.synthetic import human


def test_write_cache(tmp_path):
    paths = human.write_cache(tmp_path, seed=0)
    assert all(p.exists() and p.stat().st_size > 0 for p in paths)
    again = human.write_cache(tmp_path / "again", seed=0)
    assert [p.read_bytes() for p in paths] == [p.read_bytes() for p in again]
