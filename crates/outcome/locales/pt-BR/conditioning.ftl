# Uma cena reprovada em que a aritmética de 32 bits pode legitimamente diferir da referência além da
# tolerância (reference::conditioning). A cena continua reprovada; a nota diz por que a falha pode não
# ser do aluno.

scene-ill-conditioned = Esta cena é mal condicionada para a aritmética de 32 bits de uma GPU: um shader correto pode diferir da referência em cerca de { $estimate } aqui (a tolerância é { $tolerance }), então esta falha pode vir do arredondamento e não do seu shader. Consulte seu professor antes de mudar o código por causa dela.
cause-coverage = vértices a { $distance } do olho se deslocam { $pixels } pixels na tela ao arredondar (a margem das arestas é de { $margin } pixels)
cause-position-rounding = arredondar a posição de um ponto a { $distance } do olho muda sua cor em cerca de { $error }
cause-position-rounding-light = arredondar a posição de um ponto a { $distance } do olho, a { $light-distance } da luz { $light }, muda sua cor em cerca de { $error }
cause-normal-matrix = a matriz normal quase se cancela: K·n amplifica o arredondamento { $amplification } vezes (erro de cor de cerca de { $error })
cause-shininess = o brilho { $shininess } amplifica o arredondamento de r·e no realce especular (erro de cor de cerca de { $error })
cause-grazing-light = uma luz está no plano da superfície, então o arredondamento decide se o realce aparece (erro de cor de cerca de { $error })
cause-unrenderable = a cena não pode ser sombreada: { $reason }
