# culture_grammar: the ANTLR4-generated parser (compiler helper fills this in).
