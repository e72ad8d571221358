# ---
# jupyter:
#   jupytext:
#     cell_metadata_filter: tags,-all
#     formats: ipynb,py:percent
#     notebook_metadata_filter: kernelspec,jupytext
#     text_representation:
#       extension: .py
#       format_name: percent
#       format_version: '1.3'
#       jupytext_version: 1.19.7
#   kernelspec:
#     display_name: Python (repro)
#     language: python
#     name: repro
# ---

# %% [markdown]
# # Paper 2, Fig. 2 — the network of modules, as it ran
#
# *Combining Manipulability and Fatigue for Multi-Metric Authority Arbitration* (Fig. 2, Sec. III-A).
# The paper's three modules (green: fatigue, blue: manipulability, yellow: arbitration and the
# robot's control) run as **separate processes** that exchange Lab Streaming Layer streams
# (`repro.live`): this notebook starts a short live session with the simulated person as the
# source, records every stream, and draws the network from the recording: modules, streams,
# their rates and channel counts, and the latencies measured in this run.
#
# **Where we differ from the paper.** The paper's modules talk over UDP between a laptop and the
# robot's desktop; ours use LSL (TCP data, what Delsys, Kinect tools and LabRecorder speak),
# confined to this machine (machine-scoped discovery, a session ID of their own, and a network
# namespace when the OS allows it).  The robot is the PyBullet iiwa in real time, and the
# simulated person's push travels as a stream (`repro-push`; a real person pushes on the tool).
# The metrics are two streams (one per module) rather than one.  The EMG still reaches the
# arbitration "one every 50 samples" (App. C).  The source and the four modules run at real-time
# priority (`--realtime 50`, `SCHED_FIFO`, where the OS allows it; refused: normal priority, and
# the latencies then depend on the machine's other load), and the arbitration runs a control
# period early when a metric sample arrives within its window (`docs/live.md`).  The latencies
# are this machine's: they change from run to run, so the sidecar's `timing` panel is left out of
# `make verify`'s numeric check (tools/manifest.py); the `streams` panel is checked.

# %% tags=["parameters"]
seed: int = 0
quick: bool = False
output_dir: str = ""  # empty: build/figures (git-ignored); make figures passes figures/
duration_s: float = 20.0  # seconds of the live session (quick: 6)

# %%
import tempfile

import matplotlib.pyplot as plt

from repro.live.figure import network_tables, plot_network, run_confined
from repro.live.record import read_session
from repro.notebook import check_parameters
from repro.plotting import save_figure, use_style

p = check_parameters(seed=seed, quick=quick, output_dir=output_dir, duration_s=duration_s)
use_style()
work = tempfile.TemporaryDirectory(prefix="repro-fig02-")
run = run_confined(6.0 if p.quick else p.duration_s, f"{work.name}/rec", seed=p.seed, realtime=50)
recording = read_session(run)
tables = network_tables(recording)
tables["streams"]

# %%
tables["timing"]

# %%
fig, ax = plt.subplots(figsize=(11, 5.2))
plot_network(ax, tables)
save_figure(fig, "arbitration_fig02_network", tables, p.output_dir, allow_nan=("p50", "p99", "max"))
work.cleanup()
