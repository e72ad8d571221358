"""Paper 1 onset of fatigue (cubic fit over trials) and fatigue-factor trial weights."""

__all__: list[str] = []
