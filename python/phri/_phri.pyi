"""
libphri: the robot, its handle, movement primitives, intent inference and assessment
"""
from __future__ import annotations
import numpy
__all__: list[str] = ['ParseError', 'Robot', 'damped_least_squares', 'fit_fitts_law', 'index_of_difficulty']
class ParseError(ValueError):
    pass
class Robot:
    """
    A serial arm from a URDF, base link to tip link.
    """
    @staticmethod
    def load(path: str, base_link: str = 'base', tip_link: str = 'right_hand') -> Robot:
        """
        Reads the chain from a URDF file.
        """
    def endpoint_pose(self, q: numpy.ndarray) -> numpy.ndarray:
        """
        The tip frame in the world: a 4 × 4 homogeneous transform.
        """
    def inverse_dynamics(self, q: numpy.ndarray, v: numpy.ndarray, a: numpy.ndarray) -> numpy.ndarray:
        """
        Joint torques by recursive Newton–Euler, gravity included.
        """
    def jacobian(self, q: numpy.ndarray) -> numpy.ndarray:
        """
        The tip origin's geometric Jacobian, world-aligned: 6 × joints, linear velocity rows first, then angular.
        """
    @property
    def joint_limits(self) -> numpy.ndarray:
        """
        joints × (lower, upper), rad or m
        """
    @property
    def joint_names(self) -> list[str]:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def num_joints(self) -> int:
        ...
def damped_least_squares(jacobian: numpy.ndarray, xdot: numpy.ndarray, damping: float = 0.1) -> numpy.ndarray:
    """
    q̇ = Jᵀ (J Jᵀ + λ² I)⁻¹ ẋ for a 6-D endpoint twist (linear first, then angular, in the world).
    """
def fit_fitts_law(index_of_difficulty: numpy.ndarray, movement_time: numpy.ndarray) -> dict:
    """
    Least-squares MT = a + b·ID, with r², the slope's p and standard error.
    """
def index_of_difficulty(distance: float, width: float) -> float:
    """
    Fitts' index of difficulty, bits.
    """
