"""rampart from Python: maps, characterization, structures, GR(1) synthesis, missions.

    import rampart
    m = rampart.load_map("data/real/freiburg1_360.bt", z_max=1.5)
    c = rampart.characterize(m, templates=["tests/characterize/data/ledge-750.yaml"])
    for f in c.features[:3]:
        print(f.template, f.pose, f.score, f.regions)

See docs/python.md for the whole API. numpy is imported on first use of an array, not on import.
"""

import sys as _sys

from .errors import Error, InputError, InternalError
from ._rampart import (
    CELL_CLASSES,
    Characterization,
    Feature,
    FeatureGroup,
    Features,
    Map,
    RegionMap,
    StrategyStates,
    Structure,
    Template,
    __version__,
    batch,
    characterize,
    load_map,
    regions,
    run,
    shipped_template_dir,
    structures,
    supported_map_extensions,
    synth,
    task,
    templates,
)

# `import rampart.task` and `import rampart.structures` as well as attribute access
_sys.modules[__name__ + ".task"] = task
_sys.modules[__name__ + ".structures"] = structures

__all__ = [
    "CELL_CLASSES",
    "Characterization",
    "Error",
    "Feature",
    "FeatureGroup",
    "Features",
    "InputError",
    "InternalError",
    "Map",
    "RegionMap",
    "StrategyStates",
    "Structure",
    "Template",
    "__version__",
    "batch",
    "characterize",
    "load_map",
    "regions",
    "run",
    "shipped_template_dir",
    "structures",
    "supported_map_extensions",
    "synth",
    "task",
    "templates",
]
