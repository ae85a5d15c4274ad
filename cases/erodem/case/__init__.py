"""erodem-case: pipe-bend cases (templates, stage table, dem and post stages, studies)."""
