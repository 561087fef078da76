build-nonc/obj/ws_control.o: src/ws_control.c src/ws_internal.h \
 include/windshear.h
src/ws_internal.h:
include/windshear.h:
