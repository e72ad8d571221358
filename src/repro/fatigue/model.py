"""Paper 2 fatigue model (Peternel et al.), capacity and calibration."""

__all__: list[str] = []
