# The documentation as reference: every relative link of README.md and docs/*.md resolves.
pemo_add_gtest(test_doc_links SOURCES test_doc_links.cpp)
