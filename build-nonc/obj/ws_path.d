build-nonc/obj/ws_path.o: src/ws_path.c src/ws_internal.h \
 include/windshear.h
src/ws_internal.h:
include/windshear.h:
