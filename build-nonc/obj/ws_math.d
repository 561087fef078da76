build-nonc/obj/ws_math.o: src/ws_math.c src/ws_internal.h \
 include/windshear.h
src/ws_internal.h:
include/windshear.h:
