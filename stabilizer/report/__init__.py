"""Design reports: the pipeline that computes them and the renderer that writes them."""

from .design import DesignReport, build_design

__all__ = ["build_design", "DesignReport"]
