# benchmarks/: programs that print performance figures (not tests); run through the *.sh scripts.
find_package(Threads REQUIRED)
add_executable(field_bench field_bench.cpp)
target_link_libraries(field_bench PRIVATE erodem_field Threads::Threads)
target_compile_options(field_bench PRIVATE -Wall -Wextra)
