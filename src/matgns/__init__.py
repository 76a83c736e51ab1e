"""matgns: material-conditioned graph network simulators for granular flow.

Sub-packages: ``mpm`` (ground-truth Material Point Method generator), ``data`` (trajectory storage and the
reference GNS ``.npz`` format), ``viz`` (animations and snapshot figures).
"""

__version__ = "0.1.0"
