build-nonc/obj/ws_aero.o: src/ws_aero.c src/ws_internal.h \
 include/windshear.h
src/ws_internal.h:
include/windshear.h:
