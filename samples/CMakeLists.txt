# sample families and the C host program (nothing to build yet)
