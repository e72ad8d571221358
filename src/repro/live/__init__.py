"""Paper 2 as the online system it describes (Fig. 2, Sec. III-A, App. C-D): modules as processes
that exchange Lab Streaming Layer streams on this machine.

Streams (:data:`repro.live.streams.STREAMS`), one producer each:

================================  ==============  =======  ===========================================
name                              type            rate     channels
================================  ==============  =======  ===========================================
``repro-emg``                     EMG             1500 Hz  emg (mV)
``repro-skeleton``                MoCap           30 Hz    {shoulder,elbow,wrist}_right_{x,y,z},
                                                           shoulder_left_{x,y,z} (m, Kinect frame)
``repro-push``                    Force           200 Hz   push (N; the simulated person only)
``repro-fatigue``                 Fatigue         30 Hz    f, activation, n
``repro-manipulability``          Manipulability  30 Hz    m, m_norm, m_raw (rad/m), held, n
``repro-arbitration``             Arbitration     200 Hz   a, level, state, m, f, m_measured,
                                                           f_measured, emg_t, skeleton_t (s)
``repro-robot``                   Robot           200 Hz   force, robot_force (N), tip_x, tip_y,
                                                           tip_z (m), a, overruns
``repro-events``                  Markers         irreg.   event (text)
``repro-prompt``                  Markers         irreg.   prompt (text; ``repro calibrate``)
================================  ==============  =======  ===========================================

The metrics travel on two streams (``repro-fatigue``, ``repro-manipulability``) rather than one
``repro-metrics``: they come from two processes (Fig. 2's green and blue modules), and an LSL
stream has one producer.

Modules: :mod:`repro.live.source` (the simulated person, a recording or file replayed),
:mod:`repro.live.modules` (fatigue, manipulability, arbitration), :mod:`repro.live.robot` (the
iiwa in real time), :mod:`repro.live.record` (recording format), :mod:`repro.live.xdf` (a
recording as XDF), :mod:`repro.live.replay` (the offline chain on a recording),
:mod:`repro.live.session` (the supervisor), :mod:`repro.live.views` (live views),
:mod:`repro.live.calibrate` (App. C.3's exercises), :mod:`repro.live.analysis` (latency, drops, CPU).
"""

from repro.live.streams import STATE_NAMES, STREAMS, StreamSpec

__all__ = ["STREAMS", "STATE_NAMES", "StreamSpec"]
