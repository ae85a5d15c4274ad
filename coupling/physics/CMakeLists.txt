# coupling/physics: to be filled in
