"""Paper 2 EMG chain (linear envelope, activation, streaming filters)."""

__all__: list[str] = []
