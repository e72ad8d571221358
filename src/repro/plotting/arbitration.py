"""Plot helpers of paper 2's figures; each draws on axes it is given."""

from __future__ import annotations
