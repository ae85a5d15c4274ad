"""erodem-case: pipe-bend cases (templates, blockMesh O-grid, STL walls, OpenFOAM gas solve)."""
