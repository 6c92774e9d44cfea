"""Deprecated: the comparison study is ``unicycle.study`` (this name also meant the command
``unicycle compare``). Every name of the study is still here, with a DeprecationWarning on import."""

import warnings

from .study import *  # noqa: F401,F403
from .study import __all__, _fmt  # noqa: F401

warnings.warn("unicycle.compare is deprecated; use unicycle.study", DeprecationWarning, stacklevel=2)
