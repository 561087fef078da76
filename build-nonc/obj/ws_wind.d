build-nonc/obj/ws_wind.o: src/ws_wind.c src/ws_internal.h \
 include/windshear.h
src/ws_internal.h:
include/windshear.h:
