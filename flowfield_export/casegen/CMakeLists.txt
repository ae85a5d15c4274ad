# flowfield_export/casegen: to be filled in
