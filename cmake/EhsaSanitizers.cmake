# EHSA_SANITIZE: semicolon list, e.g. "address;undefined". Applied to every target built here.
set(EHSA_SANITIZE "" CACHE STRING "Sanitizers to enable (address;undefined)")
if(EHSA_SANITIZE)
  list(JOIN EHSA_SANITIZE "," _ehsa_san)
  add_compile_options(-fsanitize=${_ehsa_san} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${_ehsa_san})
endif()
