build-nonc/obj/ws_atmos.o: src/ws_atmos.c src/ws_internal.h \
 include/windshear.h
src/ws_internal.h:
include/windshear.h:
