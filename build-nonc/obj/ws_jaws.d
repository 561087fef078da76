build-nonc/obj/ws_jaws.o: src/ws_jaws.c src/ws_internal.h \
 include/windshear.h
src/ws_internal.h:
include/windshear.h:
