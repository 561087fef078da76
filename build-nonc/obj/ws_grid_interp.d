build-nonc/obj/ws_grid_interp.o: src/ws_grid_interp.c src/ws_internal.h \
 include/windshear.h
src/ws_internal.h:
include/windshear.h:
