// sombreamento
// iluminação de Phong
