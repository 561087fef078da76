build-nonc/obj/ws_status.o: src/ws_status.c src/ws_internal.h \
 include/windshear.h
src/ws_internal.h:
include/windshear.h:
