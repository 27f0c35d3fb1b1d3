"""phri: the robot arm of a physical human-robot interaction trial and its assessment (libphri).

Arrays in and out are NumPy. Errors are ``phri.ParseError`` (a ValueError) with the one-line
"file:line: what" message the command-line tools print.
"""

from ._phri import *  # noqa: F401,F403
