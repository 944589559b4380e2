# Compiler libraries and the `culture` driver.
add_subdirectory(driver)
