"""Freeboard's analysis commands: figures and tables from the HDF5 and CSV files that `freeboard run` and
`freeboard analyse` write. Run as `analysis/freeboard-analysis COMMAND ...` (or
`PYTHONPATH=analysis /usr/bin/python3 -m freeboard_analysis COMMAND ...`); the commands are listed in
__main__.py and analysis/README.md, the HDF5 reader is freeboard_h5.py."""
