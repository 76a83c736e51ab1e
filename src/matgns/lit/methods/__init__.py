"""One LightningModule per method, each a subclass of the shared ``GNSModule`` in its own module here (and one
``conf/model/<method>.yaml``). Every module of this package is imported, so its class registers itself in
``matgns.lit.module.METHODS``: a new method is a new file here and a new yaml, nothing else."""

import importlib
import pkgutil

for _info in pkgutil.iter_modules(__path__):
    importlib.import_module(f"{__name__}.{_info.name}")
