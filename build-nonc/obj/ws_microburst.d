build-nonc/obj/ws_microburst.o: src/ws_microburst.c src/ws_internal.h \
 include/windshear.h
src/ws_internal.h:
include/windshear.h:
