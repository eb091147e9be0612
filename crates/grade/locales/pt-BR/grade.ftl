# As mensagens do corretor aos alunos, em português do Brasil, no vocabulário da aula
# "Sombreamento e Iluminação". Todo identificador daqui existe em en/grade.ftl com os mesmos
# argumentos (um teste confere: crates/grade/tests/locales.rs).

## Etapa de leitura
read-not-found = { $file }: não foi possível ler o arquivo ({ $reason }); confira o caminho
read-not-utf8 = { $file }:{ $line }:{ $column }: o arquivo não é texto UTF-8; salve-o como UTF-8 e entregue-o de novo
read-empty = { $file }: o arquivo está vazio; comece a partir de templates/pt-BR/{ $model }.wgsl
read-too-large = { $file }: o arquivo tem { $bytes } bytes, acima do limite de { $limit } bytes; um shader tem poucos KB — entregue apenas o shader
read-not-regular = { $file }: não é um arquivo comum ({ $kind }); entregue um arquivo .wgsl

## Etapa de validação
validate-error = { $file }:{ $line }:{ $column }: o shader não é WGSL válido: { $what }
validate-error-nowhere = { $file }: o shader não é WGSL válido: { $what }
validate-too-large = { $file }: { $bytes } bytes de WGSL é mais do que este corretor analisa ({ $limit } bytes); entregue apenas o shader

## Etapa de interface (verificações estáticas e o contrato)
# `what` começa com arquivo:linha:coluna.
lint-problem = { $what }
interface-problem = { $file }: { $what }

## Cenas
scene-pass = passou: erro máximo { $error } dentro da tolerância { $tolerance }
scene-pass-reading = passou com uma leitura de Phong aceita pelo contrato ({ $reading ->
    [unnormalized] K·N não normalizada por vértice
    [object-space] a normal do objeto, com K aplicada por fragmento
   *[other] { $reading }
  }): erro máximo { $error } dentro de { $tolerance }
scene-fail = o erro máximo { $error } no pixel ({ $x }, { $y }) é { $ratio } vezes a tolerância { $tolerance }
scene-fail-coverage = a imagem cobre outros pixels que a referência: { $count ->
    [one] 1 pixel difere
   *[other] { $count } pixels diferem
  } na cobertura
nonfinite-pixels = { $count ->
    [one] 1 pixel é NaN ou infinito
   *[other] { $count } pixels são NaN ou infinitos
  } (o primeiro em x = { $x }, y = { $y })
scene-timed-out = tempo esgotado na cena { $scene } após { $seconds } s (o limite para a entrega inteira); confira se todo laço termina
scene-not-run = não renderizada: o tempo acabou antes desta cena
scene-error = não pôde ser renderizada: { $what }

## Resultado geral
summary-passed = todas as { $total } cenas passam: { $score } de { $max } pontos
summary-failed = { $passed } de { $total } cenas passam: { $score } de { $max } pontos
summary-rejected = rejeitado antes da renderização: { $count ->
    [one] 1 problema
   *[other] { $count } problemas
  } a corrigir (o primeiro: { $first })
summary-timed-out = tempo esgotado na cena { $scene } após { $seconds } s; { $passed } de { $total } cenas passam
summary-tool-error = o corretor não conseguiu avaliar esta entrega: { $what }
summary-not-done = parece inacabado (ainda renderiza o que o template renderiza): { $passed } de { $total } cenas passam

## Dicas
hint-mistake = as imagens correspondem a este erro: { $name } (distância { $distance }, contra { $reference } das imagens corretas)
hint-mistake-likely = as imagens se parecem mais com este erro, mas ele não explica tudo: { $name } (distância { $distance }, contra { $reference } das imagens corretas)
hint-or-equally = {" "}— ou, com exatamente as mesmas imagens: { $other }
hint-wrong-model = estas imagens são de { $submitted ->
    [phong] sombreamento de Phong
    [gouraud] sombreamento de Gouraud
   *[other] { $submitted }
  }, mas foi pedido { $expected ->
    [phong] sombreamento de Phong
    [gouraud] sombreamento de Gouraud
   *[other] { $expected }
  }
hint-wrong-model-advice = { $expected ->
    [phong] o sombreamento de Phong calcula a cor por fragmento: passe a posição no espaço do olho e a normal como varyings e ilumine cada fragmento com a normal renormalizada
   *[gouraud] o sombreamento de Gouraud calcula a cor por vértice: ilumine cada vértice em vs_main e passe a cor como varying
  }
hint-unfinished = as imagens mostram só a componente ambiente: as luzes (a reflexão difusa de Lambert e a componente especular de Phong) ainda não são calculadas
hint-unfinished-advice = siga os TODOs de templates/pt-BR/{ $model }.wgsl: para cada luz j < lighting.count, some C_m,d * C_l,d * max(n·l, 0) e a componente especular, multiplicadas pela atenuação
hint-term = nenhum erro conhecido explica as imagens; a componente { $term ->
    [ambient] ambiente
    [diffuse] difusa
    [specular] especular
   *[other] { $term }
  } parece multiplicada por { $factor } (o resto confere)
hint-term-advice = { $term ->
    [ambient] confira a componente ambiente C_a * I_a (material.ambient vezes lighting.ambient)
    [diffuse] confira a reflexão difusa de Lambert C_m,d * C_l,d * max(n·l, 0): o vetor normal, o vetor da luz l e as cores
   *[specular] confira a componente especular de Phong C_m,s * C_l,s * max(r·e, 0)^n com r = 2(n·l)n − l, e = normalize(−p)
  }
hint-unexplained = nenhum erro conhecido explica as imagens; o erro é maior nesta região: { $region }
hint-unexplained-advice = compare sua equação da cor com a do contrato, termo a termo, na cena { $scene }
region-lit-side = lado iluminado
region-unlit-side = lado não iluminado
region-highlight = realce especular
region-silhouette = silhueta
region-non-finite = pixels NaN ou infinitos (procure pow de um número negativo, 0/0 ou normalize de um vetor nulo)

## Uma turma inteira
batch-outside = { $file }: um link para um arquivo fora da pasta da turma; ele não é lido — entregue o próprio arquivo
batch-no-shader = { $file }: uma pasta de aluno sem phong.wgsl, gouraud.wgsl ou um único arquivo .wgsl

## As palavras do próprio terminal
term-graded-as = { $file } como { $model } em { $adapter }
term-hint = dica
term-images = imagens das cenas que falharam: { $dir }
term-status = { $status ->
    [passed] APROVADO
    [failed] REPROVADO
    [rejected] REJEITADO
   *[other] ERRO DO CORRETOR
  }
term-scene-status = { $status ->
    [pass] PASSOU
    [fail] FALHOU
    [timed-out] TEMPO ESGOTADO
    [not-run] NÃO EXECUTADA
   *[other] ERRO
  }
