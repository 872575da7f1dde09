# Type stubs of the hexproof package (python/hexproof/__init__.py).
import os
from typing import Any, Callable, Dict, Mapping, Optional, Tuple, Union, overload, Literal

import numpy as np

from . import generate as generate
from ._hexproof import Error as Error, InvalidMeshError as InvalidMeshError, Mesh as Mesh, ParseError as ParseError
from ._hexproof import Analysis

PathLike = Union[str, os.PathLike[str]]

class Report(Dict[str, Any]):
    analysis: Analysis
    @property
    def arrays(self) -> Dict[str, np.ndarray]: ...
    @property
    def summary(self) -> str: ...

@overload
def read(path: PathLike, with_info: Literal[False] = ...) -> Mesh: ...
@overload
def read(path: PathLike, with_info: Literal[True]) -> Tuple[Mesh, Dict[str, Any]]: ...
def write(mesh: Mesh, path: PathLike, point_data: Optional[Mapping[str, Any]] = ...,
          cell_data: Optional[Mapping[str, Any]] = ...) -> None: ...
def analyze(mesh: Mesh, *, lists: bool = ..., profile: str = ..., last_stage: str = ..., angle: float = ...,
            use_feature_tags: bool = ..., threads: int = ...,
            progress: Optional[Callable[[str, bool], None]] = ...) -> Report: ...
def validate(mesh: Mesh, geometry: bool = ...) -> Dict[str, Any]: ...
@overload
def from_meshio(mm: Any, cell_data: Literal[False] = ...) -> Mesh: ...
@overload
def from_meshio(mm: Any, cell_data: Literal[True]) -> Tuple[Mesh, Dict[str, np.ndarray]]: ...
def to_meshio(mesh: Mesh, cell_data: Optional[Mapping[str, Any]] = ..., point_data: Optional[Mapping[str, Any]] = ...,
              report: Optional[Report] = ...) -> Any: ...
