"""The pure numerical core: numpy/scipy only, never Textual or Rich.

Units follow the handbook (Ragsac, NASA CR-121086, 1968) throughout: exhaust velocity C and
efficiency parameter d in km/s, specific masses alpha_w and alpha_F in kg/kW, trajectory
characteristic J in m^2/s^3, times in days, gravitational parameters in km^3/s^2.
"""

from .approach import *  # noqa: F401,F403
from .coast_linked import *  # noqa: F401,F403
from .escape import *  # noqa: F401,F403
from .heliocentric import *  # noqa: F401,F403
from .mission import *  # noqa: F401,F403
from .offsets import *  # noqa: F401,F403
from .planets import *  # noqa: F401,F403
from .sizing import *  # noqa: F401,F403
from .spiral_constants import *  # noqa: F401,F403
from .spirals import *  # noqa: F401,F403
from .thrusters import *  # noqa: F401,F403
from .transition import *  # noqa: F401,F403
