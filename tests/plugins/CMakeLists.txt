# tests/plugins: to be filled in
