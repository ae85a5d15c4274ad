# flowfield_export/foam2h5: to be filled in
