# Process settings each task applies at its start (matgns.runtime); they change speed and memory, never results.
# allocator: retain -- glibc serves big tensors from the heap and keeps freed memory, so they are not page-faulted
# in on every training step (paper size: a float32 step 12.3 s -> 7.5 s, peak resident memory 4.6 -> 8.0 GB;
# cpu scale unchanged; README "Training speed"); system -- glibc's defaults. Left alone where the environment
# configures malloc (MALLOC_*_, GLIBC_TUNABLES, a preloaded jemalloc / tcmalloc / mimalloc) or the C library is
# not glibc.
allocator: retain
