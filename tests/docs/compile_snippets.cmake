# SPDX-License-Identifier: MIT
# cmake -DSOURCE_DIR=... -DCXX=... -DCXXFLAGS=... -DSTANDARD=17 -DWORK=... -P compile_snippets.cmake
# Every ```cpp block right after a <!-- compile --> line in README.md or docs/*.md is compiled,
# linked and run against include/. A block without `int main` is a snippet: its #include and
# `using` lines stay at file scope and the rest becomes the body of main(). The README must have
# at least one such block.
cmake_minimum_required(VERSION 3.25)
# Splits the string in variable `text` at index n: the first n characters go to `head`.
macro(split_at text n head)
  string(SUBSTRING "${${text}}" 0 ${n} ${head})
  string(SUBSTRING "${${text}}" ${n} -1 ${text})
endmacro()

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(GLOB pages ${SOURCE_DIR}/README.md ${SOURCE_DIR}/docs/*.md)
separate_arguments(flags UNIX_COMMAND "${CXXFLAGS}")
# Snippets name values to show them, so unused variables are allowed; every other warning fails.
list(APPEND flags -std=c++${STANDARD} -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror
     -Wno-unused-variable -Wno-unused-but-set-variable -I${SOURCE_DIR}/include)
set(count 0)
set(readme_count 0)
foreach(page IN LISTS pages)
  file(RELATIVE_PATH page_name ${SOURCE_DIR} ${page})
  file(READ ${page} rest)
  while(TRUE)
    string(FIND "${rest}" "<!-- compile -->\n```cpp\n" at)
    if(at EQUAL -1)
      break()
    endif()
    math(EXPR at "${at} + 24")  # past the marker line and the fence
    string(SUBSTRING "${rest}" ${at} -1 rest)
    string(FIND "${rest}" "\n```\n" end)
    math(EXPR end "${end} + 1")
    split_at(rest ${end} code)
    math(EXPR count "${count} + 1")
    if(page_name STREQUAL "README.md")
      math(EXPR readme_count "${readme_count} + 1")
    endif()
    if(NOT code MATCHES "int main\\(")
      # Split the snippet into file-scope lines and main's body, line by line (a string walk, since
      # C++ text is full of the semicolons CMake lists split on).
      set(top "")
      set(body "")
      while(NOT code STREQUAL "")
        string(FIND "${code}" "\n" nl)
        math(EXPR nl "${nl} + 1")
        split_at(code ${nl} line)
        if(line MATCHES "^(#|using namespace )")
          string(APPEND top "${line}")
        else()
          string(APPEND body "    ${line}")
        endif()
      endwhile()
      set(code "${top}\nint main() {\n${body}}\n")
    endif()
    set(src ${WORK}/snippet_${count}.cpp)
    file(WRITE ${src} "// From ${page_name}\n${code}")
    execute_process(COMMAND ${CXX} ${flags} ${src} -o ${WORK}/snippet_${count}
                    RESULT_VARIABLE rc ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "${page_name}: a <!-- compile --> block does not compile (${src}):\n${err}")
    endif()
    execute_process(COMMAND ${WORK}/snippet_${count} WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc OUTPUT_VARIABLE out)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "${page_name}: the <!-- compile --> block in ${src} exits with ${rc}")
    endif()
    message(STATUS "${page_name}: block ${count} compiles and runs")
  endwhile()
endforeach()
if(readme_count EQUAL 0)
  message(FATAL_ERROR "README.md has no <!-- compile --> block")
endif()
