# Process settings each task applies at its start (matgns.runtime); they change speed and memory, never results.
# allocator: retain -- glibc serves big tensors from the heap and keeps freed memory, so they are not page-faulted
# in on every training step (paper size: a float32 step 2.2x faster, peak resident memory higher; cpu scale
# unchanged; README "Training speed"); system -- glibc's defaults. Left alone where the environment configures
# malloc (MALLOC_*_, GLIBC_TUNABLES, a preloaded jemalloc / tcmalloc / mimalloc) or the C library is not glibc.
allocator: retain
