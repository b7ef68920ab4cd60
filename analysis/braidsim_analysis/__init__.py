"""braidsim analysis: figures and ParaView export for braidsim results.

Run under Debian's interpreter, /usr/bin/python3 (it has numpy, h5py, matplotlib, meshio).
"""

__version__ = "0.1.0"
