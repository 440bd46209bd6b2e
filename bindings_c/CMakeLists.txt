# isoquad.h: the public C API (no sources yet)
