"""Time paper 1's sEMG chain on this machine and store it in data/bench/realtime.json
(``repro.experiments.realtime``; Fig. 6's "real time" row reads the stored number)."""

from __future__ import annotations

from repro.experiments.realtime import store_timing, time_feature_chain

if __name__ == "__main__":
    result = time_feature_chain()
    print(
        f"{result['signal_s']:g} s of sEMG in {result['compute_s']:.3f} s: {result['real_time_factor']:.0f}x real time"
    )
    print(f"wrote {store_timing(result)}")
