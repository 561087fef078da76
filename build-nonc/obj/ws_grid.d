build-nonc/obj/ws_grid.o: src/ws_grid.c src/ws_internal.h \
 include/windshear.h
src/ws_internal.h:
include/windshear.h:
