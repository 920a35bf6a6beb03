# armbench_write_copyright(LICENSE_FILE OUTPUT UPSTREAM_NAME): the package's
# /usr/share/doc/<package>/copyright in the Debian machine-readable format (DEP-5), generated from
# the repository's LICENSE so the two cannot disagree. Recognised licences (DEP-5 short names):
# MIT ("Expat" in Debian's naming) and BSD-3-clause; any other text is a configure error naming
# the file (add its short name and its recognising sentence here). The copyright line is the
# LICENSE's own "Copyright (c) YEAR HOLDER" line. When CITATION.cff sits beside LICENSE, the header
# paragraph gets a Comment: naming the paper the software reproduces, read from its
# preferred-citation (authors, title, journal, volume, issue, pages, year), so the package, the
# README and CITATION.cff cite it the same way.

# The paper of CITATION.cff's preferred-citation as one line ("" when the file has none).
function(armbench_citation_line cff_file out_var)
  set(line "")
  if(EXISTS "${cff_file}")
    file(READ "${cff_file}" cff)
    string(FIND "${cff}" "preferred-citation:" at)
    if(at GREATER -1)
      string(SUBSTRING "${cff}" ${at} -1 paper)
      string(REGEX MATCHALL "given-names: [^\n]+\n" given "${paper}")
      string(REGEX MATCHALL "family-names: [^\n]+\n" family "${paper}")
      set(authors "")
      foreach(g f IN ZIP_LISTS given family)
        string(REGEX REPLACE "given-names: ([^\n]+)\n" "\\1" g "${g}")
        string(REGEX REPLACE "family-names: ([^\n]+)\n" "\\1" f "${f}")
        list(APPEND authors "${g} ${f}")
      endforeach()
      list(JOIN authors " and " authors)
      foreach(key title journal volume issue start end year)
        string(REGEX MATCH "\n +${key}: \"?([^\"\n]+)\"?\n" _ "${paper}")
        set(${key} "${CMAKE_MATCH_1}")
      endforeach()
      set(line "${authors}, \"${title}\", ${journal} ${volume}(${issue}):${start}-${end}, ${year}")
    endif()
  endif()
  set(${out_var} "${line}" PARENT_SCOPE)
endfunction()

function(armbench_write_copyright license_file output upstream_name)
  if(NOT EXISTS "${license_file}")
    message(FATAL_ERROR "${license_file}: missing; the Debian package needs it for its copyright file")
  endif()
  file(READ "${license_file}" text)
  if(text MATCHES "Permission is hereby granted, free of charge")
    set(short Expat)
  elseif(text MATCHES "Redistribution and use in source and binary forms" AND text MATCHES "Neither the name")
    set(short BSD-3-clause)
  else()
    message(FATAL_ERROR "${license_file}: licence not recognised (hw/packaging/copyright.cmake knows MIT and BSD-3-Clause)")
  endif()
  if(NOT text MATCHES "Copyright \\([cC]\\) ([0-9][0-9, -]*[0-9]) ([^\n]+)")
    message(FATAL_ERROR "${license_file}: no 'Copyright (c) YEAR HOLDER' line")
  endif()
  set(years "${CMAKE_MATCH_1}")
  set(holder "${CMAKE_MATCH_2}")
  # The licence text after the copyright line, as a DEP-5 field body: each line indented by one
  # space, empty lines as " .".
  string(REGEX REPLACE "^.*Copyright \\([cC]\\)[^\n]*\n" "" body "${text}")
  string(STRIP "${body}" body)
  string(REGEX REPLACE "\n[ \t]*\n" "\n.\n" body "${body}")
  string(REPLACE "\n" "\n " body "${body}")
  get_filename_component(source_dir "${license_file}" DIRECTORY)
  armbench_citation_line("${source_dir}/CITATION.cff" paper)
  set(comment "")
  if(paper)
    set(comment "Comment: reproduces ${paper} (CITATION.cff)\n")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${source_dir}/CITATION.cff")
  endif()
  file(WRITE "${output}"
       "Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/\n"
       "Upstream-Name: ${upstream_name}\n"
       "${comment}"
       "\n"
       "Files: *\n"
       "Copyright: ${years} ${holder}\n"
       "License: ${short}\n"
       " ${body}\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${license_file}")
endfunction()
