add_subdirectory(linux)
add_subdirectory(stm32)
