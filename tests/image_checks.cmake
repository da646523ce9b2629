# Shared by the image tests (include() it): check_png(FILE WIDTH HEIGHT
# MIN_BYTES) fails unless FILE is a PNG of exactly WIDTH x HEIGHT pixels and
# at least MIN_BYTES bytes (an empty plot is small); WIDTH 0 skips the size.
function(check_png f width height min_bytes)
  file(READ "${f}" sig LIMIT 8 HEX)
  if(NOT sig STREQUAL "89504e470d0a1a0a")
    message(FATAL_ERROR "${f} is not a PNG (starts with ${sig})")
  endif()
  if(width EQUAL 0)
    return()
  endif()
  # The IHDR chunk: width and height, big-endian, at bytes 16..23.
  file(READ "${f}" ihdr OFFSET 16 LIMIT 8 HEX)
  string(SUBSTRING "${ihdr}" 0 8 w)
  string(SUBSTRING "${ihdr}" 8 8 h)
  math(EXPR w "0x${w}")
  math(EXPR h "0x${h}")
  file(SIZE "${f}" size)
  if(NOT w EQUAL width OR NOT h EQUAL height OR size LESS min_bytes)
    message(FATAL_ERROR "${f}: expected a ${width} x ${height} PNG of at least ${min_bytes} bytes, got ${w} x ${h}, ${size} bytes")
  endif()
endfunction()
