# FRAME is a PNG of WIDTH x HEIGHT pixels: its signature, then the IHDR chunk's size fields.
file(READ ${FRAME} header LIMIT 24 HEX)
string(SUBSTRING "${header}" 32 8 width_field)
string(SUBSTRING "${header}" 40 8 height_field)
math(EXPR width "0x${width_field}")
math(EXPR height "0x${height_field}")
if(NOT header MATCHES "^89504e470d0a1a0a0000000d49484452" OR NOT width EQUAL ${WIDTH} OR NOT height EQUAL ${HEIGHT})
  message(FATAL_ERROR "${FRAME}: not a ${WIDTH}x${HEIGHT} PNG (${header})")
endif()
