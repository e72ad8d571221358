"""``make data`` (repro.synthetic.cache): every submodule's write_cache writes its files."""

from repro.synthetic.cache import write_all


def test_make_data_writes_the_pre_experiment_profiles(tmp_path):
    paths = write_all(tmp_path, seed=0)
    names = {p.name for p in paths}
    assert "pre_experiment.csv" in names
    assert all(p.exists() and p.stat().st_size > 0 for p in paths)
