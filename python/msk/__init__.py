"""msk: OpenSim models, kinematics, muscle paths, IK, ID, static optimisation and EMG (libmsk).

Arrays in and out are NumPy, frames first (frames x columns). ``Table.to_pandas()`` gives a
DataFrame indexed by time when pandas is installed. Errors are ``msk.ParseError`` (a ValueError)
with the one-line "file:line:column: what" message the command-line tools print.
"""

from ._msk import *  # noqa: F401,F403
from ._msk import Table, __version__  # noqa: F401


def _table_to_pandas(self):
    """The table as a pandas DataFrame indexed by time (needs pandas)."""
    try:
        import pandas
    except ImportError as e:  # pandas is optional
        raise ImportError("Table.to_pandas() needs pandas (pip install pandas)") from e
    return pandas.DataFrame(self.values, index=pandas.Index(self.time, name="time"), columns=self.labels)


Table.to_pandas = _table_to_pandas
