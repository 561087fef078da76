build-nonc/obj/ws_grid_io.o: src/ws_grid_io.c src/ws_internal.h \
 include/windshear.h
src/ws_internal.h:
include/windshear.h:
