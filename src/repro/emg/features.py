"""Paper 1 sEMG fatigue features (subbands, energy separation, AIE/AIF)."""

__all__: list[str] = []
